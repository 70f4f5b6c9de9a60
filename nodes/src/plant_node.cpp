#include "tecs/nodes/plant_node.hpp"

#include <chrono>
#include <csignal>
#include <optional>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/engine/run_sink.hpp"
#include "tecs/engine/tick_engine.hpp"
#include "tecs/exec/clock.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/nodes/disk_reserve.hpp"
#include "tecs/nodes/health_report.hpp"
#include "tecs/nodes/peer_wait.hpp"
#include "tecs/nodes/plant_authority.hpp"
#include "tecs/nodes/plant_cycle.hpp"
#include "tecs/nodes/plant_drivers.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::nodes {

namespace {

// The peers a run needs before its first tick, and who is missing.
struct Peers {
  const dds::TelemetryWriters& telemetry;
  const dds::ActuatorCommandReader& commands;
  std::uint32_t frame_readers = 0;
  std::uint32_t instance_readers = 0;
  bool want_commands = true;
  std::uint32_t command_writers = 1;  // the active source and its standbys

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
  nlohmann::json rg = health_json(std::string(core::names::kPlant), opt.mode, plant.timing().control_period_ns, health,
                                  period_errors.count() > 0 ? &period_errors : nullptr);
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

// Each source of tecs/ActuatorCommand: its first tick, its answers, how many the plant took,
// and whether it was named (control_authority.hpp). An unnamed one that answered is said.
nlohmann::json command_sources_json(const std::vector<CommandInbox::SourceCount>& counts, const engine::ControlAuthority& policy) {
  nlohmann::json all = nlohmann::json::object();
  for (const auto& c : counts) {
    const bool named = policy.named(c.source);
    all[c.source] = {{"first_tick", c.first_tick}, {"answers", c.answers}, {"taken", c.taken}, {"named", named}};
    if (!named && c.answers > 0) {
      exec::log::warn("{} commands from {} (from tick {}), a source nobody named: recorded, never applied", c.answers, c.source,
                      c.first_tick);
    }
  }
  return all;
}

// --handover TICK:SOURCE, each as a request to the authority.
void schedule_handovers(const std::vector<std::string>& asked, engine::ControlAuthority& authority) {
  for (const auto& h : asked) {
    const auto colon = h.find(':');
    std::int64_t tick = -1;
    try {
      if (colon != std::string::npos) tick = std::stoll(h.substr(0, colon));
    } catch (const std::exception&) {
    }
    if (tick < 0 || colon + 1 >= h.size()) throw std::invalid_argument("--handover " + h + ": expected TICK:SOURCE");
    authority.request(h.substr(colon + 1), tick);
  }
}

// The controllers a run needs matched before tick 0: the active one, its standbys, and every
// one a handover names.
std::uint32_t command_writers(const PlantNodeOptions& opt) {
  std::set<std::string> sources = {opt.source};
  sources.insert(opt.standby_sources.begin(), opt.standby_sources.end());
  for (const auto& h : opt.handovers) sources.insert(h.substr(h.find(':') + 1));
  return static_cast<std::uint32_t>(sources.size());
}

// The domain, its writes batched from now on (publish_telemetry flushes each tick); Cyclone
// sets it for the domains there are, so after the participant is made.
const dds::Domain& batching(const dds::Domain& domain) {
  dds::enable_write_batching();
  return domain;
}

// The plant node's DDS endpoints and its run, from the start to the report.
class PlantNode {
 public:
  PlantNode(const PlantNodeOptions& opt, const std::string& yaml);
  core::ExitStatus run();

 private:
  // Until every peer is matched, so the first tick is not lost; false: not (run_control says why).
  bool wait_for_peers();
  std::string missing() const;
  core::RunResult run_ticks(PlantCycle& cycle, PlantAuthority& authority, exec::PeriodErrorHistogram& period_errors_ns);
  std::optional<std::string> lost_data() const;
  bool write_reports(const PlantCycle& cycle, const PlantAuthority& authority, const exec::PeriodErrorHistogram& period_errors_ns,
                     double wall_s, const core::RunResult& result);
  void report(const PlantCycle& cycle, const PlantAuthority& authority, const exec::PeriodErrorHistogram& period_errors_ns,
              double wall_s) const;

  const PlantNodeOptions& opt_;
  const core::Scenario scenario_;
  plant::Plant plant_;
  engine::FolderSink sink_;
  DiskReserve reserve_;  //!< room for the last files when the disk fills up
  engine::TickEngine engine_;
  const bool want_commands_;
  dds::Domain domain_;
  // Before the recording's readers: a request written as soon as a reader of tecs/HandoverRequest
  // is matched (tecs swap started with the stack) must reach this one (volatile durability).
  PlantAuthority authority_;
  std::optional<PlantRecording> recording_;
  dds::TelemetryWriters telemetry_;
  dds::ActuatorCommandReader commands_;
  dds::StatusWriter status_;
  dds::HealthWriter health_;
  dds::RunControlWriter run_control_;
  dds::ScenarioWriter scenario_topic_;
  std::vector<CommandInbox::SourceCount> source_counts_;  // what each source sent, at the run's end
};

PlantNode::PlantNode(const PlantNodeOptions& opt, const std::string& yaml)
    : opt_(opt),
      scenario_(core::parse_scenario(yaml, opt.node.scenario_path)),
      plant_(scenario_),
      sink_(opt.out_dir, scenario_),
      reserve_(opt.out_dir),
      engine_(plant_, &sink_),
      want_commands_(!opt.without_reel_controller),
      domain_(join_run(opt.node.dds)),
      authority_(domain_, plant_.timing().control_period_ns, opt.source, opt.standby_sources),
      // Its readers before the plant's own: a controller that has matched the plant's command
      // reader has seen them too (one participant announces them in order).
      recording_(opt.recording.file.empty() ? std::nullopt : std::make_optional<PlantRecording>(domain_, opt.recording)),
      telemetry_(batching(domain_), scenario_.segments.size(), scenario_.bodies.size()),
      commands_(domain_),
      status_(domain_, std::string(core::names::kPlant)),
      health_(domain_, std::string(core::names::kPlant), opt.mode, plant_.timing().control_period_ns),
      run_control_(domain_, plant_.timing().ticks, plant_.timing().control_period_ns, opt.mode),
      scenario_topic_(domain_) {
  // The scenario and the run's mode, for nodes that configure from the topics (transient-local).
  scenario_topic_.write(scenario_, yaml);
  run_control_.write(0, 0, dds::RunState::starting);
}

std::string PlantNode::missing() const {
  const bool has_planner = scenario_.crawler_index().has_value();
  const std::uint32_t writers = command_writers(opt_);
  const std::uint32_t frame_readers = opt_.expected_frame_readers >= 0 ? static_cast<std::uint32_t>(opt_.expected_frame_readers)
                                                                       : (want_commands_ ? writers + (has_planner ? 1 : 0) : 0);
  const Peers peers{telemetry_,     commands_, frame_readers, static_cast<std::uint32_t>(opt_.expected_instance_readers),
                    want_commands_, writers};
  std::vector<std::pair<std::string, std::uint32_t>> recorded_writers;
  if (recording_ && want_commands_) recorded_writers.emplace_back("tecs/ActuatorCommand", writers);
  if (recording_ && want_commands_ && has_planner) recorded_writers.emplace_back("tecs/Guidance", 1);
  const std::string r = recording_ ? recording_->unmatched(recorded_writers) : std::string();
  return peers.missing() + (r.empty() ? "" : " (the recording's readers of" + r + ")");
}

bool PlantNode::wait_for_peers() {
  status_.write(-1, dds::NodeState::starting, "waiting for peers");
  const PeerWait wait = nodes::wait_for_peers([&] { return missing(); }, opt_.node.match_timeout_s);
  if (wait == PeerWait::timed_out) {
    exec::log::error("peers not matched within {} s:{} (domain {}, partition {})", opt_.node.match_timeout_s, missing(), domain_.id(),
                     domain_.partition());
    run_control_.write(0, 0, dds::RunState::failed, "peers not matched:" + missing());
  }
  return wait == PeerWait::matched;
}

core::RunResult PlantNode::run_ticks(PlantCycle& cycle, PlantAuthority& authority, exec::PeriodErrorHistogram& period_errors_ns) {
  const DriverContext context{cycle,
                              commands_,
                              status_,
                              authority,
                              scenario_.segments.size(),
                              want_commands_,
                              opt_.node.peer_timeout_s,
                              opt_.handover_timeout_s,
                              opt_.failover_ticks,
                              plant_.timing().control_period_ns,
                              cycle.start_ns(),
                              exec::stop_flag(),
                              &source_counts_};
  return opt_.mode == dds::TimeMode::realtime ? run_realtime(context, period_errors_ns) : run_lockstep(context);
}

void PlantNode::report(const PlantCycle& cycle, const PlantAuthority& authority, const exec::PeriodErrorHistogram& period_errors_ns,
                       double wall_s) const {
  nlohmann::json rg = rate_group_json(opt_, plant_, cycle, wall_s, period_errors_ns);
  rg["handovers"] = engine::handovers_json(authority.policy().handovers());
  rg["retransmitted_bytes"] = telemetry_.frame.retransmitted_bytes();  // tecs/SensorFrame sent again: lost datagrams
  rg["command_sources"] = command_sources_json(source_counts_, authority.policy());
  const bool written = write_health_report((std::filesystem::path(opt_.out_dir) / "rate_group.json").string(), rg);
  if (!(write_health_report(opt_.node.health_report, rg) && written)) throw std::runtime_error("the plant's health report was not written");
}

// Why the run lost data, if it did: its recording or its timeseries.csv could not be written.
std::optional<std::string> PlantNode::lost_data() const {
  const std::string at = " (the run stopped at tick " + std::to_string(plant_.tick()) + ")";
  if (const auto r = recording_ ? recording_->failure() : std::nullopt) return "recording: " + *r + at;
  if (sink_.write_error()) return "output: " + *sink_.write_error() + at;
  return std::nullopt;
}

// summary.json and rate_group.json, each whole or not at all; false (logged, naming the file)
// when one could not be written.
bool PlantNode::write_reports(const PlantCycle& cycle, const PlantAuthority& authority, const exec::PeriodErrorHistogram& period_errors_ns,
                              double wall_s, const core::RunResult& result) {
  try {
    engine_.finish(wall_s, result);
    report(cycle, authority, period_errors_ns, wall_s);
    return true;
  } catch (const std::exception& e) {
    exec::log::error("{}", e.what());
    return false;
  }
}

core::ExitStatus PlantNode::run() {
  if (!wait_for_peers()) return exec::stop_requested() ? core::ExitStatus::stopped : core::ExitStatus::failed;
  if (recording_) recording_->start();
  engine_.start();
  const std::int64_t start_ns = exec::monotonic_ns() + 20'000'000;
  run_control_.write(0, 0, dds::RunState::running);
  PlantCycle cycle(engine_, PlantWriters{telemetry_, status_, health_, run_control_}, start_ns);
  PlantAuthority& authority = authority_;
  schedule_handovers(opt_.handovers, authority.policy());
  exec::PeriodErrorHistogram period_errors_ns;
  const core::RunResult ticks = run_ticks(cycle, authority, period_errors_ns);
  const std::optional<std::string> data_lost = lost_data();
  if (data_lost) reserve_.release();  // before anyone writes the last files (the peers too, on the run's end)
  // A full disk is an expected end: the run stops at a tick boundary, every file left valid.
  const core::RunResult result = data_lost ? core::RunResult::failed(*data_lost) : ticks;
  cycle.finish_progress();
  // The final state, tick N, as a frame too (the output folder's last row): in every recording
  // and live view; no node answers it.
  if (result.ok()) cycle.publish();
  // The end of the run: the nodes stop on it.
  const bool stopped = data_lost || exec::stop_requested();  // the peers end cleanly
  run_control_.write(plant_.tick(), plant_.time_ns(),
                     result.ok() ? dds::RunState::finished : (stopped ? dds::RunState::stopped : dds::RunState::failed),
                     result.ok() ? "" : result.text());
  cycle.publish_health();
  const double wall_s = static_cast<double>(exec::monotonic_ns() - start_ns) * 1e-9;
  sink_.add_to_summary("handovers", engine::handovers_json(authority.policy().handovers()));
  const bool reports_written = write_reports(cycle, authority, period_errors_ns, wall_s, result);
  status_.write(plant_.tick(), result.ok() ? dds::NodeState::finished : dds::NodeState::failed, result.text());
  exec::log::info("{}: {}; last tick {}, {:.3f} s wall", scenario_.name, result.text(), plant_.tick(), wall_s);
  const RecordingResult recorded = recording_ ? recording_->finish(opt_.record_linger_s, wall_s) : RecordingResult{};
  if (data_lost || !reports_written || recorded.write_error) return core::ExitStatus::lost_data;
  if (result.ok()) return recorded.lost > 0 ? core::ExitStatus::lost_data : core::ExitStatus::success;
  return exec::stop_requested() ? core::ExitStatus::stopped : core::ExitStatus::failed;
}

}  // namespace

core::ExitStatus run_plant_node(const PlantNodeOptions& opt) {
  const exec::StopOnSignal stop_on_signal;
  PlantNode node(opt, core::read_text_file(opt.node.scenario_path));
  return node.run();
}

}  // namespace tecs::nodes
