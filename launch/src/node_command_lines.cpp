#include "tecs/launch/node_command_lines.hpp"

#include "tecs/core/node_names.hpp"
#include "tecs/dds/topic_registry.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/launch/node_placement.hpp"

namespace tecs::launch {

namespace {

namespace names = core::names;

// The per-instance telemetry topics (keyed: one instance per segment or body): the same values
// as tecs/SensorFrame; recorded only with --record-instances.
bool per_instance_topic(const dds::TopicInfo& t) { return t.profile == dds::QosProfile::telemetry && t.descriptor->m_nkeys > 0; }

// What every node is given of the DDS run besides domain and partition: --dds-config, and
// --secure with the keystore's absolute path (each node's --identity defaults to its own name).
std::vector<std::string> dds_arguments(const CommandLineInputs& in) {
  std::vector<std::string> a;
  if (!in.options.dds_config.empty()) a.insert(a.end(), {"--dds-config", in.options.dds_config});
  if (!in.plan.keystore.empty()) a.insert(a.end(), {"--secure", in.plan.keystore});
  return a;
}

std::string logs(const CommandLineInputs& in, const std::string& node) { return (in.plan.out / "logs" / (node + ".log")).string(); }

std::size_t swapped_in(const LaunchPlan& plan) {
  std::size_t n = 0;
  for (const auto& sw : plan.swaps) n += sw.implementation.empty() ? 0 : 1;
  return n;
}

// The first words of a node of the stack: its binary, the scenario, the run, its log.
std::vector<std::string> node_start(const CommandLineInputs& in, const std::string& binary, const std::string& node) {
  std::vector<std::string> a = {(in.bin / ("tecs-" + binary)).string(),
                                in.plan.scenario_file,
                                "--domain",
                                std::to_string(in.plan.domain),
                                "--partition",
                                in.plan.partition,
                                "--peer-timeout",
                                std::to_string(in.options.peer_timeout_s),
                                "--match-timeout",
                                std::to_string(in.options.match_timeout_s),
                                "--log-level",
                                exec::log::console_level_name()};
  const std::vector<std::string> dds = dds_arguments(in);
  a.insert(a.end(), dds.begin(), dds.end());
  a.insert(a.end(), {"--log-file", logs(in, node)});
  return a;
}

// The last words: where it runs, at what priority, where its health goes.
void node_end(const CommandLineInputs& in, const std::string& node, std::vector<std::string>& a) {
  const std::string placed = node == names::kStandbyController ? std::string(names::kReelController) : node;
  if (in.plan.cpus.count(placed)) a.insert(a.end(), {"--cpus", in.plan.cpus.at(placed)});
  if (runs_in_background(in.options.pin, node)) a.emplace_back("--sched-batch");
  a.insert(a.end(), {"--health-report", (in.plan.out / "rate_groups" / (node + ".json")).string()});
  if (in.options.rt_priority != 0) a.insert(a.end(), {"--rt-priority", std::to_string(in.options.rt_priority)});
}

// The plant's own: its output, mode, the peers to wait for, handovers, its recording.
void plant_arguments(const CommandLineInputs& in, std::vector<std::string>& a) {
  const LaunchOptions& opt = in.options;
  const LaunchPlan& plan = in.plan;
  const bool standby = !opt.standby.empty();
  const bool record = plan.records();
  const bool has_crawler = plan.scenario.crawler_index().has_value();
  a.insert(a.end(), {"--out", plan.out.string(), "--mode", std::string(dds::to_string(opt.mode))});
  // SensorFrame readers before the first tick: the reel controller (and its standby), the
  // crawler planner (also when left out: their replacements read it too) and the recording.
  if (record || standby || swapped_in(plan) > 0) {
    const std::size_t readers = 1 + (standby ? 1 : 0) + swapped_in(plan) + (has_crawler ? 1 : 0) + (record ? 1 : 0);
    a.insert(a.end(), {"--expect-peers", std::to_string(readers)});
  }
  for (const auto& sw : plan.swaps) a.insert(a.end(), {"--handover", std::to_string(sw.tick) + ":" + sw.source});
  if (record && opt.record_instances) a.insert(a.end(), {"--expect-instance-readers", "1"});
  if (standby) a.insert(a.end(), {"--standby-source", std::string(names::kStandbyController)});
  a.insert(a.end(), {"--handover-timeout", std::to_string(opt.handover_timeout_s), "--failover-ticks", std::to_string(opt.failover_ticks)});
  if (plan.plant_records) {
    a.insert(a.end(), {"--record", (plan.out / "recording.mcap").string(), "--record-every", std::to_string(opt.record_every)});
    a.emplace_back("--record-topics");
    a.insert(a.end(), in.recorded_topics.begin(), in.recorded_topics.end());
    if (plan.cpus.count(std::string(names::kRecorder))) a.insert(a.end(), {"--record-cpus", plan.cpus.at(std::string(names::kRecorder))});
  }
}

}  // namespace

std::vector<std::string> recorded_topics(const LaunchOptions& opt) {
  if (!opt.record_topics.empty()) return opt.record_topics;
  std::vector<std::string> topics;
  for (const auto& t : dds::all_topics()) {
    if (opt.record_instances || !per_instance_topic(t)) topics.push_back(t.name);
  }
  return topics;
}

std::vector<std::string> plant_command_line(const CommandLineInputs& in) {
  const std::string node(names::kPlant);
  std::vector<std::string> a = node_start(in, node, node);
  plant_arguments(in, a);
  node_end(in, node, a);
  return a;
}

std::vector<std::string> reel_controller_command_line(const CommandLineInputs& in, const std::string& node) {
  std::vector<std::string> a = node_start(in, std::string(names::kReelController), node);
  const Swap* swap = nullptr;
  for (const auto& sw : in.plan.swaps) {
    if (!sw.implementation.empty() && sw.source == node) swap = &sw;
  }
  if (swap) {
    a.insert(a.end(), {"--controller", swap->implementation, "--source", node, "--from-tick", std::to_string(swap->tick)});
  } else if (!in.options.controller.empty()) {
    a.insert(a.end(), {"--controller", in.options.controller});
  }
  if (node == names::kStandbyController) a.emplace_back("--standby");
  // The source the plant applies, said (it is the default): a line printed for --without then
  // names what a replacement must write (docs/dds.md, the authority rule).
  if (node == names::kReelController) a.insert(a.end(), {"--source", node});
  node_end(in, node, a);
  return a;
}

std::vector<std::string> crawler_command_line(const CommandLineInputs& in) {
  const std::string node(names::kCrawler);
  std::vector<std::string> a = node_start(in, node, node);
  a.insert(a.end(), {"--state-file", (in.plan.out / "state" / "crawler.state").string()});
  node_end(in, node, a);
  return a;
}

std::vector<std::string> recorder_command_line(const CommandLineInputs& in) {
  const LaunchPlan& plan = in.plan;
  const std::string writers = std::to_string(1 + (in.options.standby.empty() ? 0 : 1) + swapped_in(plan));
  std::vector<std::string> a = {(in.bin / "tecs-recorder").string(),
                                "--domain",
                                std::to_string(plan.domain),
                                "--partition",
                                plan.partition,
                                "--out",
                                (plan.out / "recording.mcap").string(),
                                "--wait-for",
                                "tecs/ActuatorCommand=" + writers,
                                "--first-tick",
                                "0",
                                "--record-every",
                                std::to_string(in.options.record_every),
                                "--log-level",
                                exec::log::console_level_name(),
                                "--log-file",
                                logs(in, std::string(names::kRecorder))};
  if (plan.scenario.crawler_index()) a.insert(a.end(), {"--wait-for", "tecs/Guidance"});
  if (in.options.mode == dds::TimeMode::lockstep) a.emplace_back("--commands-every-tick");
  a.emplace_back("--topics");
  a.insert(a.end(), in.recorded_topics.begin(), in.recorded_topics.end());
  const std::vector<std::string> dds = dds_arguments(in);
  a.insert(a.end(), dds.begin(), dds.end());
  if (plan.cpus.count(std::string(names::kRecorder))) a.insert(a.end(), {"--cpus", plan.cpus.at(std::string(names::kRecorder))});
  return a;
}

std::vector<std::string> bridge_command_line(const CommandLineInputs& in) {
  std::vector<std::string> a = {(in.bin / "tecs").string(),
                                "bridge",
                                "--domain",
                                std::to_string(in.plan.domain),
                                "--partition",
                                in.plan.partition,
                                "--port",
                                std::to_string(in.options.live_port),
                                "--log-level",
                                exec::log::console_level_name(),
                                "--log-file",
                                logs(in, std::string(names::kBridge))};
  const std::vector<std::string> dds = dds_arguments(in);
  a.insert(a.end(), dds.begin(), dds.end());
  return a;
}

}  // namespace tecs::launch
