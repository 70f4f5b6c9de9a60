// `tecs verify FILE`: holds a node against a recording, tick by tick, field by field.
//   --controller NAME: a reel controller in this process, fed the recorded sensors and guidance
//       (what the node read), against the recorded tecs/ActuatorCommand of --source;
//   --planner NAME: a crawler planner in this process, fed the recorded sensors, against the
//       recorded tecs/Guidance (planned a tick ahead: frame k gives the guidance of tick k+1);
//   --node reel-controller|crawler --domain D --partition P: a process someone started (ours or
//       not) on that domain and partition: the recorded inputs are published to it in lockstep,
//       as replay does (run control and scenario included), and its answers compared.
// The node is configured from the recorded scenario (tecs/Scenario) or --scenario, activated on
// the first frame and updated on every tick the recorded node computed (a tick whose recorded
// command is held, or that has none, is skipped: the node's law did not run on it). A recording
// of the same node agrees bit for bit; --tolerance and --relative loosen that (verify_compare.hpp).
//
// Exit status: 0 every tick agrees; 1 a divergence (the first is printed: tick, topic, field,
// both values) or a refusal; 2 a recording or scenario that cannot be used.
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "recording_decoders.hpp"
#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/node_names.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/raw_endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/dds/topic_registry.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/stand_in_plant.hpp"
#include "verify_compare.hpp"
#include "verify_recording.hpp"

namespace tecs::apps {

namespace {

struct VerifyOptions {
  std::string file;
  std::string controller;  // in process: a reel controller
  std::string planner;     // in process: a crawler planner
  std::string node;        // external: reel-controller or crawler
  nodes::DdsRun dds;
  std::string source{core::names::kReelController};  // whose recorded commands to hold a controller against
  std::string scenario;
  std::vector<std::string> tolerance;
  double relative = 0.0;
  int show = 1;
  std::string report;
  double answer_timeout_s = 10.0;
  double match_timeout_s = 30.0;  // --node: how long to wait for it
};

void compare_commands(Comparison& c, std::int64_t tick, std::int64_t time_ns, const core::ActuatorCommand& recorded,
                      const core::ActuatorCommand& ours) {
  const std::size_t n = std::max(recorded.reel_rate_m_per_s.size(), ours.reel_rate_m_per_s.size());
  for (std::size_t k = 0; k < n; ++k) {
    auto at = [k](const std::vector<double>& v) { return k < v.size() ? std::optional<double>(v[k]) : std::nullopt; };
    c.check(tick, time_ns, "reel_rate_m_per_s[" + std::to_string(k) + "]", at(recorded.reel_rate_m_per_s), at(ours.reel_rate_m_per_s));
  }
  c.check(tick, time_ns, "crawler_rate_m_per_s", recorded.crawler_rate_m_per_s, ours.crawler_rate_m_per_s);
  c.end_tick(tick);
}

void compare_guidance(Comparison& c, std::int64_t time_ns, const core::Guidance& recorded, const core::Guidance& ours) {
  const std::int64_t tick = recorded.tick;
  c.check(tick, time_ns, "crawler_rate_m_per_s", recorded.crawler_rate_m_per_s, ours.crawler_rate_m_per_s);
  c.check(tick, time_ns, "planned_travel_m", recorded.planned_travel_m, ours.planned_travel_m);
  c.check(tick, time_ns, "planned_speed_m_per_s", recorded.planned_speed_m_per_s, ours.planned_speed_m_per_s);
  const std::size_t n = std::max(recorded.reel_feedforward_m_per_s.size(), ours.reel_feedforward_m_per_s.size());
  for (std::size_t k = 0; k < n; ++k) {
    auto at = [k](const std::vector<double>& v) { return k < v.size() ? std::optional<double>(v[k]) : std::nullopt; };
    c.check(tick, time_ns, "reel_feedforward_m_per_s[" + std::to_string(k) + "]", at(recorded.reel_feedforward_m_per_s),
            at(ours.reel_feedforward_m_per_s));
  }
  c.check(tick, time_ns, "phase", static_cast<double>(recorded.phase), static_cast<double>(ours.phase));
  c.end_tick(tick);
}

struct Outcome {
  std::int64_t held = 0, missing = 0;
  std::optional<std::string> refusal;
  std::optional<std::string> note;
};

// --controller: in this process, from the recorded sensors and guidance.
Outcome verify_controller(const VerifyOptions& opt, const RecordedRun& run, Comparison& cmp) {
  Outcome out;
  const std::int64_t period_ns = core::control_timing(run.scenario.simulation).control_period_ns;
  auto controller = controllers::make_reel_controller(opt.controller);
  controller->configure(run.scenario);
  const bool planned = run.scenario.crawler_index().has_value() && !run.guidance.empty();
  core::ActuatorCommand ours;
  for (const auto& [tick, frame] : run.frames) {
    const auto rc = run.commands.find(tick);
    if (rc == run.commands.end()) {
      if (!run.complete) {
        out.note = "the recording ends at tick " + std::to_string(tick) + " (incomplete file): verified up to the tick before";
        break;
      }
      ++out.missing;  // in real time a node that falls behind skips ticks
      continue;
    }
    if (rc->second.held) {
      ++out.held;
      continue;
    }
    const auto g = run.guidance.find(tick);
    if (planned && tick >= 1 && g == run.guidance.end()) {
      if (!run.complete) {
        out.note = "the recording ends at tick " + std::to_string(tick) + " (incomplete file): verified up to the tick before";
        break;
      }
      throw UnusableRecording(opt.file + ": tick " + std::to_string(tick) + " has a tecs/ActuatorCommand but no tecs/Guidance");
    }
    try {
      if (!controller->active()) controller->activate(frame);
      controller->update(frame.time_ns, period_ns, frame, planned && tick >= 1 ? &g->second : nullptr, ours);
    } catch (const std::exception& e) {
      out.refusal = "tick " + std::to_string(tick) + ": controller " + opt.controller + " refused: " + e.what();
      break;
    }
    compare_commands(cmp, tick, frame.time_ns, rc->second.command, ours);
  }
  return out;
}

// --planner: in this process, from the recorded sensors; frame k against the guidance of k+1.
Outcome verify_planner(const VerifyOptions& opt, const RecordedRun& run, Comparison& cmp) {
  Outcome out;
  const std::int64_t period_ns = core::control_timing(run.scenario.simulation).control_period_ns;
  auto planner = controllers::make_crawler_planner(opt.planner);
  planner->configure(run.scenario);
  core::Guidance ours;
  for (const auto& [tick, frame] : run.frames) {
    const auto rg = run.guidance.find(tick + 1);
    if (rg == run.guidance.end()) {
      ++out.missing;
      continue;
    }
    try {
      if (!planner->active()) planner->activate(frame);
      planner->update(frame.time_ns, period_ns, frame, ours);
    } catch (const std::exception& e) {
      out.refusal = "tick " + std::to_string(tick) + ": planner " + opt.planner + " refused: " + e.what();
      break;
    }
    compare_guidance(cmp, (tick + 1) * period_ns, rg->second, ours);
  }
  return out;
}

// --node: the recorded inputs, tick by tick, into a process on the domain and partition.
Outcome verify_external(const VerifyOptions& opt, const RecordedRun& run, Comparison& cmp);

int run_verify(const VerifyOptions& opt) {
  const int targets = (opt.controller.empty() ? 0 : 1) + (opt.planner.empty() ? 0 : 1) + (opt.node.empty() ? 0 : 1);
  if (targets != 1) throw std::invalid_argument("give one of --controller NAME, --planner NAME and --node NODE");
  if (!opt.node.empty() && opt.node != core::names::kReelController && opt.node != core::names::kCrawler) {
    throw std::invalid_argument("--node " + opt.node + ": reel-controller or crawler");
  }
  if (!opt.node.empty() && opt.dds.partition.empty()) throw std::invalid_argument("--node needs --domain and --partition");
  const Tolerances tolerances = Tolerances::parse(opt.tolerance, opt.relative);
  const RecordedRun run = read_recorded_run(opt.file, opt.scenario, opt.source);
  const bool guidance = !opt.planner.empty() || opt.node == core::names::kCrawler;
  if (!guidance && run.commands.empty()) throw UnusableRecording(opt.file + ": no tecs/ActuatorCommand of " + opt.source);
  if (guidance && run.guidance.empty()) throw UnusableRecording(opt.file + ": no tecs/Guidance samples");
  Comparison cmp(guidance ? "tecs/Guidance" : "tecs/ActuatorCommand", tolerances, opt.show);
  const std::string who = !opt.controller.empty() ? opt.controller : !opt.planner.empty() ? opt.planner : "the node";
  const Outcome out = !opt.controller.empty() ? verify_controller(opt, run, cmp)
                      : !opt.planner.empty()  ? verify_planner(opt, run, cmp)
                                              : verify_external(opt, run, cmp);
  if (out.note) exec::log::warn("{}", *out.note);
  std::string notes;
  if (out.missing)
    notes += "; " + std::to_string(out.missing) + " ticks without a recorded answer skipped (the recorded node did not answer them)";
  if (out.held) notes += "; " + std::to_string(out.held) + " ticks whose recorded command was held skipped (its law did not run on them)";
  const std::string what =
      opt.file + ": " +
      (opt.node.empty() ? who : opt.node + " on domain " + std::to_string(opt.dds.domain) + ", partition " + opt.dds.partition) +
      " against the recorded " + (guidance ? std::string("tecs/Guidance") : "tecs/ActuatorCommand of " + opt.source);
  cmp.print(what, who, notes);
  if (out.refusal) std::cout << "error: " << *out.refusal << "\n";
  const bool ok = cmp.agree() && !out.refusal;
  std::cout << (ok ? "agree" : "DIVERGE") << "\n";
  if (!opt.report.empty()) {
    nlohmann::json j = cmp.json();
    j["recording"] = opt.file;
    if (!opt.controller.empty()) j["controller"] = opt.controller;
    if (!opt.planner.empty()) j["planner"] = opt.planner;
    if (!opt.node.empty()) j["node"] = opt.node;
    j["ticks_without_command"] = out.missing;
    j["ticks_held"] = out.held;
    j["agree"] = ok;
    if (out.refusal) j["refusal"] = *out.refusal;
    std::ofstream(opt.report) << j.dump(2) << "\n";
  }
  return ok ? 0 : 1;
}

// The recorded bytes of the inputs the node reads, by tick (and the scenario's).
struct RecordedInputs {
  std::optional<recording::Bytes> scenario;
  std::map<std::int64_t, recording::Bytes> frames, guidance;
};
RecordedInputs recorded_inputs(const std::string& file) {
  recording::McapReader reader = open_recording(file, "tecs verify");
  RecordedInputs in;
  recording::MessageFilter f;
  f.topics = {"tecs/Scenario", "tecs/SensorFrame", "tecs/Guidance"};
  reader.for_each_message(f, [&](const recording::MessageView& m) {
    recording::Bytes bytes(m.data.begin(), m.data.end());
    if (m.channel.topic == "tecs/Scenario") {
      if (!in.scenario) in.scenario = std::move(bytes);
      return;
    }
    const std::int64_t tick = cdr::read_stamp(m.data).tick;
    (m.channel.topic == "tecs/SensorFrame" ? in.frames : in.guidance)[tick] = std::move(bytes);
  });
  return in;
}

// The node under test, in lockstep: the recorded inputs published tick by tick in the plant's
// place (nodes::StandInPlant), its answer to each taken and compared with the recorded one.
class ExternalNode {
 public:
  ExternalNode(const VerifyOptions& opt, const RecordedRun& run, const RecordedInputs& in)
      : opt_(opt),
        run_(run),
        in_(in),
        controller_(opt.node == core::names::kReelController),
        timing_(core::control_timing(run.scenario.simulation)),
        domain_(nodes::join_run(opt.dds)),
        frames_(domain_, dds::topic_info("tecs/SensorFrame")),
        plant_(domain_, timing_.ticks, timing_.control_period_ns),
        commands_(domain_),
        answers_(domain_) {
    if (controller_ && !in.guidance.empty()) guidance_.emplace(domain_, dds::topic_info("tecs/Guidance"));
    if (in.scenario) plant_.publish_scenario(*in.scenario);
    plant_.start();
  }
  //! Its frame reader and its writer, within 30 s.
  void wait() const;
  Outcome run(Comparison& cmp);

 private:
  // Tick k's answer (the node answers every frame); false when none came in time.
  bool exchange(std::int64_t tick);
  void compare(std::int64_t tick, Outcome& out, Comparison& cmp) const;

  const VerifyOptions& opt_;
  const RecordedRun& run_;
  const RecordedInputs& in_;
  const bool controller_;
  const core::Timing timing_;
  dds::Domain domain_;
  dds::RawWriter frames_;
  std::optional<dds::RawWriter> guidance_;
  nodes::StandInPlant plant_;
  dds::ActuatorCommandReader commands_;
  dds::GuidanceReader answers_;
  core::ActuatorCommand command_;
  core::Guidance answer_;
};

void ExternalNode::wait() const {
  auto missing = [&] {
    const bool writer = controller_ ? commands_.matched_writers() > 0 : answers_.matched_writers() > 0;
    return frames_.matched_readers() > 0 && writer ? std::string() : " the node";
  };
  exec::say("tecs verify: waiting up to {} s (--match-timeout) for {} on DDS domain {}, partition {}", opt_.match_timeout_s, opt_.node,
            opt_.dds.domain, opt_.dds.partition);
  if (plant_.wait_for_node(missing, opt_.match_timeout_s) != nodes::PeerWait::matched) {
    throw UnusableRecording(fmt::format("no {} on DDS domain {}, partition {} within {} s: nothing verified", opt_.node, opt_.dds.domain,
                                        opt_.dds.partition, opt_.match_timeout_s));
  }
}

bool ExternalNode::exchange(std::int64_t tick) {
  if (guidance_ && in_.guidance.count(tick)) guidance_->write(in_.guidance.at(tick));
  if (guidance_) guidance_->flush();
  frames_.write(in_.frames.at(tick));
  frames_.flush();
  const std::int64_t answer_tick = controller_ ? tick : tick + 1;
  bool got = false;
  return plant_.await_answer(
      [&] {
        if (controller_) {
          commands_.take([&](const dds::ReceivedCommand& c) {
            if (got || c.tick() != answer_tick || c.source() != opt_.source) return;
            c.decode(command_);
            got = true;
          });
        } else {
          answers_.take([&](const dds::ReceivedGuidance& g) {
            if (got || g.tick() != answer_tick) return;
            g.decode(answer_);
            got = true;
          });
        }
        return got;
      },
      opt_.answer_timeout_s);
}

void ExternalNode::compare(std::int64_t tick, Outcome& out, Comparison& cmp) const {
  const std::int64_t answer_tick = controller_ ? tick : tick + 1;
  const bool recorded = controller_ ? run_.commands.count(tick) && !run_.commands.at(tick).held : run_.guidance.count(tick + 1) > 0;
  if (!recorded) {
    ++(controller_ && run_.commands.count(tick) ? out.held : out.missing);
  } else if (controller_) {
    compare_commands(cmp, tick, run_.frames.at(tick).time_ns, run_.commands.at(tick).command, command_);
  } else {
    compare_guidance(cmp, answer_tick * timing_.control_period_ns, run_.guidance.at(answer_tick), answer_);
  }
}

Outcome ExternalNode::run(Comparison& cmp) {
  Outcome out;
  for (const auto& [tick, frame] : run_.frames) {
    if (!exchange(tick)) {
      out.refusal =
          "tick " + std::to_string(tick) + ": no answer from " + opt_.node + " within " + std::to_string(opt_.answer_timeout_s) + " s";
      break;
    }
    compare(tick, out, cmp);
  }
  plant_.finish(run_.frames.empty() ? 0 : run_.frames.rbegin()->first + 1, false);
  frames_.wait_for_acks(5.0);
  return out;
}

Outcome verify_external(const VerifyOptions& opt, const RecordedRun& run, Comparison& cmp) {
  const RecordedInputs in = recorded_inputs(opt.file);
  ExternalNode node(opt, run, in);
  node.wait();
  return node.run(cmp);
}

}  // namespace

CommandRunner add_verify_command(CLI::App& app) {
  auto opt = std::make_shared<VerifyOptions>();
  std::string names;
  for (const auto& n : controllers::reel_controller_names()) names += (names.empty() ? "" : ", ") + n;
  auto* cmd =
      app.add_subcommand("verify",
                         "Hold a node against a recording tick by tick: a reel controller or a crawler planner in this process, or a\n"
                         "process on a domain and partition (ours or not), fed the recorded inputs; print the first divergence\n"
                         "(tick, topic, field, both values) and a summary.\n"
                         "Exit status: 0 agree; 1 diverge; 2 the recording cannot be used.\n"
                         "Example: tecs verify out/crawl/recording.mcap --controller paper\n"
                         "         tecs verify out/crawl/recording.mcap --planner mht\n"
                         "         tecs verify out/crawl/recording.mcap --node reel-controller --domain 9 --partition hil");
  cmd->add_option("file", opt->file, "MCAP recording (tecs launch writes OUT/recording.mcap)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--controller", opt->controller, "A reel controller to verify in this process: " + names);
  cmd->add_option("--planner", opt->planner, "A crawler planner to verify in this process: mht");
  cmd->add_option("--node", opt->node, "A node process to verify (reel-controller or crawler), on --domain and --partition");
  nodes::add_dds_options(*cmd, opt->dds, "replay", "of the --node", false);
  cmd->add_option("--source", opt->source,
                  "The recorded controller to hold it against, by source name (default reel-controller; a run with a standby "
                  "or a swap has several); with --node, the source the node answers as");
  cmd->add_option("--scenario", opt->scenario, "Scenario to configure it from (default: the recorded tecs/Scenario)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--tolerance", opt->tolerance,
                  "X: largest |difference| that agrees, every field; FIELD=X: for one field (reel_rate_m_per_s covers "
                  "every element); repeatable (default: bit for bit)");
  cmd->add_option("--relative", opt->relative, "Also agree within this fraction of |recorded|")->check(nodes::non_negative_number());
  cmd->add_option("--show", opt->show, "Divergences to print (default 1: the first)")->check(nodes::non_negative_number());
  cmd->add_option("--report", opt->report, "Also write the result as JSON to this file");
  cmd->add_option("--answer-timeout", opt->answer_timeout_s, "--node: seconds to wait for each answer")->check(nodes::positive_number());
  cmd->add_option("--match-timeout", opt->match_timeout_s, "--node: seconds to wait for the node to join (then exit 2)")
      ->check(nodes::positive_number())
      ->capture_default_str();
  return [opt] {
    try {
      return run_verify(*opt);
    } catch (const UnusableRecording& e) {
      exec::log::error("{}", e.what());
      return 2;
    } catch (const core::ScenarioError& e) {
      exec::log::error("{}", e.what());
      return 2;
    } catch (const std::invalid_argument& e) {
      exec::log::error("{}", e.what());
      return 2;
    }
  };
}

}  // namespace tecs::apps
