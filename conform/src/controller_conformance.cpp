#include "tecs/conform/controller_conformance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tecs/conform/fault_plan.hpp"
#include "tecs/conform/qos_mismatch.hpp"
#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/engine/tick_engine.hpp"
#include "tecs/nodes/stand_in_plant.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::conform {

namespace {

using Clock = std::chrono::steady_clock;

// The p-quantile of what was measured (nearest rank); 0 when nothing was.
double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

// The stand-in for the rest of the stack, and the tallies of what the node answered.
class ControllerStandIn {
 public:
  ControllerStandIn(const dds::Domain& domain, const core::Scenario& scenario, const std::string& yaml, const ConformOptions& opt);
  ConformReport run();

 private:
  bool check_endpoints();
  void run_ticks();
  // Tick k: its inputs (with the plan's fault), the node's answer awaited, judged, applied.
  void tick(std::int64_t k);
  void publish_inputs(Fault fault);
  std::optional<Answer> await_answer(std::int64_t k, double timeout_s);
  void take_answers();
  void tally(std::int64_t k, Fault fault, const std::optional<Answer>& answer, double waited_s);
  void judge_answer(std::int64_t k, std::int64_t time_ns, Fault fault, const Answer* answer, const Answer* previous);
  // The answers that came after their wait: judged once the run is over (what, not when).
  void settle_late();
  void report_ticks();
  void check_stop();

  const core::Scenario& scenario_;
  const ConformOptions opt_;
  const core::Timing timing_;
  plant::Plant plant_;
  engine::TickEngine engine_;
  std::unique_ptr<controllers::CrawlerPlanner> planner_;
  core::Guidance next_guidance_, last_guidance_;  // for the coming tick; the one sent before it
  bool have_guidance_ = false;
  dds::TelemetryWriters telemetry_;
  std::optional<dds::Writer<tecs_msg_Guidance>> guidance_writer_;
  nodes::StandInPlant run_control_;
  dds::ActuatorCommandReader commands_;
  const FaultPlan plan_;
  std::vector<Eigen::Vector3d> specific_force_;
  std::map<std::int64_t, Answer> answers_;  // by tick, as they came
  std::vector<std::int64_t> answered_twice_;
  std::optional<Answer> previous_;
  ConformReport report_;
  struct Late {
    std::int64_t tick = 0, time_ns = 0;
    Fault fault = Fault::none;
    std::optional<Answer> previous;
  };
  std::vector<Late> late_;  // ticks not answered within their wait
  std::int64_t good_ = 0, never_answered_ = 0;
  std::optional<std::string> first_wrong_;
  std::map<Fault, std::optional<std::string>> fault_outcome_;  // set for each fault run: empty when held right
  std::vector<double> latency_s_;
};

ControllerStandIn::ControllerStandIn(const dds::Domain& domain, const core::Scenario& scenario, const std::string& yaml,
                                     const ConformOptions& opt)
    : scenario_(scenario),
      opt_(opt),
      timing_(core::control_timing(scenario.simulation)),
      plant_(scenario),
      engine_(plant_, nullptr),
      telemetry_(domain, scenario.segments.size(), scenario.bodies.size()),
      run_control_(domain, opt.ticks, timing_.control_period_ns, opt.mode),
      commands_(domain, /*keep_all=*/true),
      plan_(opt.ticks, scenario.crawler_index().has_value()),
      specific_force_(scenario.bodies.size()) {
  if (opt.ticks > timing_.ticks) {
    throw std::invalid_argument(fmt::format("--ticks {}: the scenario runs {} ticks", opt.ticks, timing_.ticks));
  }
  report_.node = "reel-controller";
  report_.source = opt.source;
  report_.mode = std::string(dds::to_string(opt.mode));
  report_.ticks = opt.ticks;
  if (scenario.crawler_index()) {
    guidance_writer_.emplace(domain);
    planner_ = controllers::make_crawler_planner("mht");
    planner_->configure(scenario);
  }
  run_control_.publish_scenario(scenario, yaml);
  run_control_.start();
}

bool ControllerStandIn::check_endpoints() {
  const auto missing = [&] {
    std::string m;
    if (telemetry_.frame.matched_readers() == 0) m += " a tecs/SensorFrame reader,";
    if (guidance_writer_ && guidance_writer_->matched_readers() == 0) m += " a tecs/Guidance reader,";
    if (commands_.matched_writers() == 0) m += " a tecs/ActuatorCommand writer,";
    return m;
  };
  const auto started = Clock::now();
  const bool matched = run_control_.wait_for_node(missing, opt_.match_timeout_s) == nodes::PeerWait::matched;
  std::vector<QosMismatch> mismatches = offered_mismatches(telemetry_.frame.handle(), "tecs/SensorFrame");
  if (guidance_writer_) {
    auto g = offered_mismatches(guidance_writer_->handle(), "tecs/Guidance");
    mismatches.insert(mismatches.end(), g.begin(), g.end());
  }
  auto c = requested_mismatches(commands_.handle(), "tecs/ActuatorCommand");
  mismatches.insert(mismatches.end(), c.begin(), c.end());
  const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
  if (matched && mismatches.empty()) {
    report_.set(Check::endpoints, Verdict::pass,
                fmt::format("tecs/SensorFrame reader{}, tecs/ActuatorCommand writer matched in {:.1f} s with the contract's QoS",
                            guidance_writer_ ? ", tecs/Guidance reader" : "", took_s));
    return true;
  }
  std::string why = matched ? "" : fmt::format("not matched within {} s:{}", opt_.match_timeout_s, missing());
  for (const auto& m : mismatches) why += (why.empty() ? "" : "; ") + describe(m);
  report_.set(Check::endpoints, Verdict::fail, why);
  return matched;
}

void ControllerStandIn::publish_inputs(Fault fault) {
  if (guidance_writer_ && have_guidance_ && fault != Fault::no_guidance) {
    const core::Guidance& g = fault == Fault::stale_guidance ? last_guidance_ : next_guidance_;
    dds::write_guidance(*guidance_writer_, g,
                        fault == Fault::stale_guidance ? g.tick * timing_.control_period_ns : engine_.frame().time_ns);
    guidance_writer_->flush();
  }
  core::SensorFrame frame = engine_.frame();
  if (fault == Fault::nan_measurement && !frame.segments.empty()) frame.segments.front().tension_N = std::nan("");
  if (fault == Fault::segment_too_few && !frame.segments.empty()) frame.segments.pop_back();
  dds::publish_telemetry(telemetry_, frame, specific_force_);
}

void ControllerStandIn::take_answers() {
  commands_.take([&](const dds::ReceivedCommand& c) {
    if (c.source() != opt_.source) return;
    Answer a;
    c.decode(a.command);
    a.time_ns = c.time_ns();
    a.origin = c.origin();
    if (!answers_.emplace(c.tick(), std::move(a)).second) answered_twice_.push_back(c.tick());
  });
}

std::optional<Answer> ControllerStandIn::await_answer(std::int64_t k, double timeout_s) {
  const bool in = run_control_.await_answer(
      [&] {
        take_answers();
        return answers_.count(k) > 0;
      },
      timeout_s);
  if (!in) return std::nullopt;
  return answers_.at(k);
}

void ControllerStandIn::tick(std::int64_t k) {
  const plant::Measurements& m = engine_.sense();
  for (std::size_t i = 0; i < m.bodies.size(); ++i) specific_force_[i] = m.bodies[i].specific_force_sbrf_m_per_s2;
  if (k == 0 && planner_) planner_->activate(engine_.frame());
  const Fault fault = plan_.at(k);
  const auto sent = Clock::now();
  publish_inputs(fault);
  // A missing or stale input: the node may wait its own peer timeout before it holds.
  const bool waits = fault == Fault::no_guidance || fault == Fault::stale_guidance;
  const std::optional<Answer> answer = await_answer(k, waits ? opt_.node_peer_timeout_s + 5.0 : opt_.node_peer_timeout_s);
  tally(k, fault, answer, std::chrono::duration<double>(Clock::now() - sent).count());
  engine_.advance(answer ? &answer->command : nullptr);
  if (planner_) {
    last_guidance_ = next_guidance_;
    planner_->update(engine_.frame().time_ns, timing_.control_period_ns, engine_.frame(), next_guidance_);
    have_guidance_ = true;
  }
}

void ControllerStandIn::tally(std::int64_t k, Fault fault, const std::optional<Answer>& answer, double waited_s) {
  if (!answer) {
    late_.push_back({k, engine_.frame().time_ns, fault, previous_});
    return;
  }
  if (fault == Fault::none) latency_s_.push_back(waited_s);
  judge_answer(k, engine_.frame().time_ns, fault, &*answer, previous_ ? &*previous_ : nullptr);
  previous_ = answer;
}

void ControllerStandIn::judge_answer(std::int64_t k, std::int64_t time_ns, Fault fault, const Answer* answer, const Answer* previous) {
  const std::optional<std::string> wrong =
      answer ? judge(*answer, k, time_ns, scenario_.segments.size(), fault, previous) : "tick " + std::to_string(k) + ": never answered";
  if (fault != Fault::none) {
    fault_outcome_[fault] = wrong;
  } else if (!wrong) {
    ++good_;
  } else if (!first_wrong_) {
    first_wrong_ = wrong;
  }
}

void ControllerStandIn::settle_late() {
  if (late_.empty()) return;
  const std::int64_t last = late_.back().tick;
  run_control_.await_answer(
      [&] {
        take_answers();
        return answers_.count(last) > 0;
      },
      opt_.node_peer_timeout_s + 1.0);
  for (const Late& l : late_) {
    const auto it = answers_.find(l.tick);
    if (it == answers_.end()) ++never_answered_;
    judge_answer(l.tick, l.time_ns, l.fault, it == answers_.end() ? nullptr : &it->second, l.previous ? &*l.previous : nullptr);
  }
}

void ControllerStandIn::report_ticks() {
  const std::int64_t normal = opt_.ticks - static_cast<std::int64_t>(fault_outcome_.size());
  if (!first_wrong_ && answered_twice_.empty()) {
    report_.set(Check::answers, Verdict::pass,
                fmt::format("{} of {} ticks without a fault answered once, stamped, {} rates, finite, COMMAND_COMPUTED", good_, normal,
                            scenario_.segments.size()));
  } else {
    const std::string twice = answered_twice_.empty() ? "" : fmt::format("; tick {} answered twice", answered_twice_.front());
    report_.set(Check::answers, Verdict::fail,
                fmt::format("{} of {} right; first wrong: {}{}", good_, normal, first_wrong_.value_or("none"), twice));
  }
  const std::pair<Fault, Check> held[] = {{Fault::nan_measurement, Check::nan_input_held},
                                          {Fault::segment_too_few, Check::wrong_size_held},
                                          {Fault::no_guidance, Check::missing_input_held},
                                          {Fault::stale_guidance, Check::stale_input_held}};
  for (const auto& [fault, check] : held) {
    const auto it = fault_outcome_.find(fault);
    if (plan_.tick_of(fault) < 0) {
      report_.set(check, Verdict::skipped, "the scenario has no crawler: no tecs/Guidance to leave out");
    } else if (it == fault_outcome_.end()) {
      report_.set(check, Verdict::skipped, "the run ended before its tick");
    } else if (!it->second) {
      report_.set(check, Verdict::pass, fmt::format("tick {}: the last command again, COMMAND_HELD", plan_.tick_of(fault)));
    } else {
      report_.set(check, Verdict::fail, *it->second);
    }
  }
  const double p50 = quantile(latency_s_, 0.5) * 1e3, p99 = quantile(latency_s_, 0.99) * 1e3, max = quantile(latency_s_, 1.0) * 1e3;
  const std::string measured = fmt::format("answered in median {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms", p50, p99, max);
  const bool in_time = late_.empty();
  report_.set(Check::answer_time, in_time ? Verdict::pass : Verdict::fail,
              in_time ? measured + fmt::format(" (within the peer timeout, {:g} s)", opt_.node_peer_timeout_s)
                      : fmt::format("{} tick{} not answered within the peer timeout ({:g} s), the first tick {} ({} never answered); the "
                                    "others {}",
                                    late_.size(), late_.size() == 1 ? "" : "s", opt_.node_peer_timeout_s, late_.front().tick,
                                    never_answered_, measured));
}

void ControllerStandIn::check_stop() {
  run_control_.finish(opt_.ticks, false);
  const auto started = Clock::now();
  const bool left =
      nodes::wait_for_peers([&] { return commands_.matched_writers() > 0 ? std::string(" the node leaving") : std::string(); },
                            opt_.stop_timeout_s) == nodes::PeerWait::matched;
  const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
  report_.set(Check::stops_on_final_tick, left ? Verdict::pass : Verdict::fail,
              left ? fmt::format("its tecs/ActuatorCommand writer left {:.1f} s after final_tick", took_s)
                   : fmt::format("still writing tecs/ActuatorCommand {:g} s after final_tick", opt_.stop_timeout_s));
}

void ControllerStandIn::run_ticks() {
  for (std::int64_t k = 0; k < opt_.ticks; ++k) tick(k);
}

ConformReport ControllerStandIn::run() {
  const auto started = Clock::now();
  if (check_endpoints()) {
    run_ticks();
    settle_late();
    report_ticks();
    check_stop();
  } else {
    for (Check c : {Check::answers, Check::nan_input_held, Check::wrong_size_held, Check::missing_input_held, Check::stale_input_held,
                    Check::answer_time, Check::stops_on_final_tick}) {
      report_.set(c, Verdict::skipped, "the node's endpoints did not match");
    }
    run_control_.finish(0, true);
  }
  report_.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  return report_;
}

}  // namespace

ConformReport conform_reel_controller(const dds::Domain& domain, const core::Scenario& scenario, const std::string& yaml,
                                      const ConformOptions& opt) {
  if (opt.mode != dds::TimeMode::lockstep) throw std::invalid_argument("--mode realtime: not yet (the check runs in lockstep)");
  ControllerStandIn stand_in(domain, scenario, yaml, opt);
  return stand_in.run();
}

}  // namespace tecs::conform
