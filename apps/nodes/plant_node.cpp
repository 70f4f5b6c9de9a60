#include "plant_node.hpp"

#include <chrono>
#include <csignal>
#include <fstream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "control_authority.hpp"
#include "health_report.hpp"
#include "node_scenario.hpp"
#include "plant_cycle.hpp"
#include "plant_drivers.hpp"

#include "tecs/core/scenario_loader.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/exec/clock.hpp"
#include "tecs/exec/real_time_priority.hpp"
#include "tecs/plant/plant.hpp"
#include "tecs/plant/run_output.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/core/text_file.hpp"

namespace tecs::nodes {

namespace {

// The peers a run needs before its first tick, and who is missing.
struct Peers {
  const dds::TelemetryWriters& telemetry;
  const dds::Reader<tecs_msg_ActuatorCommand>& commands;
  std::uint32_t frame_readers = 0;
  std::uint32_t instance_readers = 0;
  bool want_commands = true;
  std::uint32_t command_writers = 1;  // the active source and its standbys

  bool matched() const { return missing().empty(); }
  std::string missing() const {
    std::string m;
    if (want_commands && commands.matched_writers() < command_writers) {
      m += " " + std::to_string(command_writers - commands.matched_writers()) + " reel controller(s) (tecs/ActuatorCommand)";
    }
    if (telemetry.frame.matched_readers() < frame_readers) {
      m += " (" + std::to_string(frame_readers - telemetry.frame.matched_readers()) + " more tecs/SensorFrame readers)";
    }
    if (telemetry.segments.matched_readers() < instance_readers || telemetry.accel.matched_readers() < instance_readers ||
        telemetry.nav.matched_readers() < instance_readers)
      m += " (per-instance telemetry readers)";
    return m;
  }
};

// The rate group's report: beside summary.json, so a run's health is in its folder.
nlohmann::json rate_group_json(const PlantNodeOptions& opt, const plant::Plant& plant, const PlantCycle& cycle, double wall_s,
                               const exec::PeriodErrorHistogram& period_errors) {
  const exec::RateGroupHealth& health = cycle.health();
  nlohmann::json rg =
      health_json("plant", opt.mode, plant.timing().control_period_ns, health, period_errors.count() > 0 ? &period_errors : nullptr);
  rg["ticks"] = plant.tick();
  rg["control_period_ns"] = plant.timing().control_period_ns;
  rg["late_commands"] = health.late_inputs;  // the plant's late inputs are late actuator commands
  rg["overruns"] = health.slips;
  rg["wall_time_s"] = wall_s;
  rg["ticks_per_wall_second"] = wall_s > 0.0 ? static_cast<double>(plant.tick()) / wall_s : 0.0;
  // The same second by second (whole seconds only): the median is the stack's own pace, the
  // minimum the host's worst stall.
  const exec::WallSecondTicks::Summary each = cycle.ticks_each_second();
  rg["ticks_in_each_wall_second"] = {{"seconds", each.seconds}, {"min", each.min}, {"median", each.median}, {"max", each.max}};
  return rg;
}

// One key more in the run's summary.json (written by plant::RunOutput).
void add_to_summary(const std::string& out_dir, const std::string& key, const nlohmann::json& value) {
  const std::filesystem::path path = std::filesystem::path(out_dir) / "summary.json";
  std::ifstream in(path);
  nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  in.close();
  if (summary.is_discarded()) return;
  summary[key] = value;
  std::ofstream(path) << summary.dump(2) << "\n";
}

// --handover TICK:SOURCE, each into the authority's schedule; returns the sources named.
std::vector<std::string> schedule_handovers(const std::vector<std::string>& asked, ControlAuthority& authority) {
  std::vector<std::string> sources;
  for (const auto& h : asked) {
    const auto colon = h.find(':');
    std::int64_t tick = -1;
    try {
      if (colon != std::string::npos) tick = std::stoll(h.substr(0, colon));
    } catch (const std::exception&) {
    }
    if (tick < 0 || colon + 1 >= h.size()) throw std::invalid_argument("--handover " + h + ": expected TICK:SOURCE");
    authority.schedule(tick, h.substr(colon + 1));
    sources.push_back(h.substr(colon + 1));
  }
  return sources;
}

// The controllers a run needs matched before tick 0: the active one, its standbys, and every
// one a handover names.
std::uint32_t command_writers(const PlantNodeOptions& opt) {
  std::set<std::string> sources = {opt.source};
  sources.insert(opt.standby_sources.begin(), opt.standby_sources.end());
  for (const auto& h : opt.handovers) sources.insert(h.substr(h.find(':') + 1));
  return static_cast<std::uint32_t>(sources.size());
}

}  // namespace

int run_plant_node(const PlantNodeOptions& opt) {
  const exec::StopOnSignal stop_on_signal;
  const std::string yaml = core::read_text_file(opt.node.scenario_path);
  const core::Scenario scenario = core::parse_scenario(yaml, opt.node.scenario_path);
  plant::Plant plant(scenario);
  plant::RunOutput output(opt.out_dir, scenario);
  const bool realtime = opt.mode == "realtime";
  const bool want_commands = !opt.without_reel_controller;
  const auto& timing = plant.timing();
  const dds::TimeMode mode = realtime ? dds::TimeMode::realtime : dds::TimeMode::lockstep;

  dds::Domain domain = join_run(opt.node.dds);
  // Its readers before the plant's own: a controller that has matched the plant's command
  // reader has seen them too (one participant announces them in order).
  std::optional<PlantRecording> recording;
  if (!opt.recording.file.empty()) recording.emplace(domain, opt.recording);
  dds::enable_write_batching();  // publish_telemetry flushes each tick
  dds::TelemetryWriters telemetry(domain, scenario.segments.size(), scenario.bodies.size());
  dds::Reader<tecs_msg_ActuatorCommand> commands(domain);
  dds::StatusWriter status(domain, "plant");
  dds::HealthWriter health(domain, "plant", mode, timing.control_period_ns);
  dds::RunControlWriter run_control(domain, timing.ticks, timing.control_period_ns, mode);
  dds::Writer<tecs_msg_ScenarioText> scenario_topic(domain);
  // The scenario and the run's mode, for nodes that configure from the topics (transient-local).
  dds::write_scenario(scenario_topic, scenario, yaml);
  run_control.write(0, 0, dds::RunState::starting);

  // Wait until every peer is matched, so the first tick is not lost.
  const bool has_planner = scenario.crawler_index().has_value();
  const Peers peers{
      telemetry,
      commands,
      static_cast<std::uint32_t>(opt.expected_frame_readers >= 0 ? opt.expected_frame_readers
                                                                 : (want_commands ? command_writers(opt) + (has_planner ? 1 : 0) : 0)),
      static_cast<std::uint32_t>(opt.expected_instance_readers),
      want_commands,
      command_writers(opt)};
  status.write(-1, dds::NodeState::starting, "waiting for peers");
  const std::int64_t match_deadline = exec::monotonic_ns() + static_cast<std::int64_t>(opt.node.match_timeout_s * 1e9);
  std::vector<std::pair<std::string, std::uint32_t>> recorded_writers;
  if (recording && want_commands) recorded_writers.emplace_back("tecs/ActuatorCommand", command_writers(opt));
  if (recording && want_commands && has_planner) recorded_writers.emplace_back("tecs/Guidance", 1);
  auto missing = [&] {
    const std::string r = recording ? recording->unmatched(recorded_writers) : std::string();
    return peers.missing() + (r.empty() ? "" : " (the recording's readers of" + r + ")");
  };
  while (!missing().empty()) {
    if (exec::stop_requested()) return 2;
    if (exec::monotonic_ns() > match_deadline) {
      exec::log::error("peers not matched within {} s:{} (domain {}, partition {})", opt.node.match_timeout_s, missing(), domain.id(),
                       domain.partition());
      run_control.write(0, 0, dds::RunState::failed, "peers not matched:" + missing());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  if (recording) recording->start();
  output.write(plant.measure());
  const std::int64_t start_ns = exec::monotonic_ns() + 20'000'000;
  run_control.write(0, 0, dds::RunState::running);
  PlantCycle cycle(scenario, plant, output, PlantWriters{telemetry, status, health, run_control}, start_ns);
  ControlAuthority authority(domain, timing.control_period_ns, opt.source, opt.standby_sources);
  schedule_handovers(opt.handovers, authority);
  const DriverContext context{cycle,
                              commands,
                              status,
                              authority,
                              scenario.segments.size(),
                              want_commands,
                              opt.node.peer_timeout_s,
                              opt.handover_timeout_s,
                              opt.failover_ticks,
                              timing.control_period_ns,
                              start_ns,
                              exec::stop_flag()};
  exec::PeriodErrorHistogram period_errors_ns;
  const std::string status_text = realtime ? run_realtime(context, period_errors_ns) : run_lockstep(context);
  cycle.finish_progress();
  const bool completed = status_text == "completed";
  // The final state, tick N, as a frame too (the output folder's last row): in every recording
  // and live view; no node answers it.
  if (completed) cycle.publish();
  // The end of the run: the nodes stop on it.
  run_control.write(plant.tick(), plant.time_ns(),
                    completed ? dds::RunState::finished : (exec::stop_requested() ? dds::RunState::stopped : dds::RunState::failed),
                    completed ? "" : status_text);
  cycle.publish_health();
  const double wall_s = static_cast<double>(exec::monotonic_ns() - start_ns) * 1e-9;
  output.finish(plant.measure(), plant.integrator().stats(), plant.initial_equilibrium(), wall_s, status_text);
  nlohmann::json rg = rate_group_json(opt, plant, cycle, wall_s, period_errors_ns);
  rg["handovers"] = authority.handovers_json();
  rg["retransmitted_bytes"] = telemetry.frame.retransmitted_bytes();  // tecs/SensorFrame sent again: lost datagrams
  add_to_summary(opt.out_dir, "handovers", rg["handovers"]);
  write_health_report((std::filesystem::path(opt.out_dir) / "rate_group.json").string(), rg);
  write_health_report(opt.node.health_report, rg);
  status.write(plant.tick(), completed ? dds::NodeState::finished : dds::NodeState::failed, status_text);
  exec::log::info("{}: {} at tick {}, {:.3f} s wall", scenario.name, status_text, plant.tick(), wall_s);
  const bool recording_lost = recording && recording->finish(opt.record_linger_s, wall_s).lost > 0;
  if (completed) return recording_lost ? 3 : 0;
  return exec::stop_requested() ? 2 : 1;
}

}  // namespace tecs::nodes
