// `tecs launch`: the multi-process stack on a private DDS domain and partition. Starts every
// node as its own process, waits until they are matched (the plant does that), runs the
// scenario to its end and stops them. Ctrl-C or SIGTERM stops the run cleanly (every node
// flushes its output). A node that dies ends the run with its name and exit status, and a
// non-zero status of the launcher. `--without NODE` leaves a node out so that another
// implementation — another binary, another host, a bench box — answers on the same topics.
// Every topic is recorded to OUT/recording.mcap unless --no-record: by the plant itself, off its
// hot path (plant_recording.hpp), or, when the plant is not ours (--without plant), by a
// tecs-recorder node, whose telemetry readers the plant waits for (--expect-peers). Each node
// logs to the terminal and to OUT/logs/NODE.log.
// The per-instance telemetry topics repeat what tecs/SensorFrame carries: recorded only with
// --record-instances. Each node writes its rate group's health (--health-report) to
// OUT/rate_groups/NODE.json; the launcher gathers them into rate_group.json (`nodes`).
// --pin / --cpu NODE=CPUS place the nodes on CPUs (node_placement.hpp). In real time,
// --rt-priority N runs the nodes under SCHED_FIFO and --idle-poll keeps every CPU from going
// idle (idle_pollers.hpp).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <system_error>

#include "commands.hpp"
#include "idle_pollers.hpp"
#include "network_hosts.hpp"
#include "node_placement.hpp"
#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/real_time_priority.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/dds/domain.hpp"
#include "tecs/dds/network_config.hpp"
#include "tecs/dds/topic_registry.hpp"
#include "tecs/security/credentials.hpp"

extern char** environ;

namespace tecs::apps {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kNodes = {"plant", "reel-controller", "crawler"};

struct LaunchOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> without;
  std::string mode = "lockstep";
  std::string dds_config;
  std::string keystore;      // --secure DIR: every node runs with its identity in this keystore
  std::string hosts;         // --hosts FILE: each node on a host of its own (network namespaces made for the run)
  std::uint32_t domain = 0;  // 0: one of the run's own (from the launcher's pid and time)
  std::string partition;     // empty: one of the run's own
  std::string controller;
  double peer_timeout_s = 10.0;
  bool no_record = false;
  bool pin = false;
  std::vector<std::string> cpu;            // NODE=CPUS
  bool record_instances = false;           // the per-instance telemetry topics too
  std::vector<std::string> record_topics;  // empty: every topic but the per-instance ones
  std::int64_t record_every = 1;           // per-tick topics: every Nth tick
  std::string recorder = "plant";          // who records: the plant in process, or a tecs-recorder process
  int live_port = 0;                       // > 0: a tecs bridge on this port (Foxglove Studio, live)
  int rt_priority = 0;                     // SCHED_FIFO priority of the nodes (0: the default policy)
  bool idle_poll = false;                  // keep every CPU busy at idle priority while the run lasts
  std::vector<std::string> standby;        // nodes to back with a hot standby (reel-controller)
  std::vector<std::string> respawn;        // NODE or NODE=N: restart it when it dies, at most N times (3)
  std::vector<std::string> swaps;          // TICK:CONTROLLER, as tecs run --swap
  double handover_timeout_s = 5.0;
  int failover_ticks = 2;
};

constexpr const char* kStandbySource = "reel-controller-standby";

// --swap TICK:X, as `tecs run --swap`: X an implementation starts one more reel controller,
// source reel-controller-X, activated on tick TICK's frame; X a source already in the run
// (reel-controller, reel-controller-standby, one swapped in before) hands back to it.
struct Swap {
  std::int64_t tick = 0;
  std::string source;
  std::string controller;  // the implementation to start; empty: a source already there
};
std::vector<Swap> parse_swaps(const std::vector<std::string>& asked, bool standby) {
  std::vector<Swap> swaps;
  std::set<std::string> sources = {"reel-controller"};
  if (standby) sources.insert(kStandbySource);
  for (const auto& a : asked) {
    const auto colon = a.find(':');
    Swap s;
    try {
      s.tick = colon == std::string::npos ? -1 : std::stoll(a.substr(0, colon));
    } catch (const std::exception&) {
      s.tick = -1;
    }
    if (s.tick < 0 || colon + 1 >= a.size()) throw std::runtime_error("--swap " + a + ": expected TICK:CONTROLLER, e.g. 30000:passive");
    const std::string to = a.substr(colon + 1);
    if (sources.count(to)) {
      s.source = to;
    } else {
      s.controller = to;
      s.source = "reel-controller-" + to;
      if (!sources.insert(s.source).second) throw std::runtime_error("--swap " + a + ": " + s.source + " is started twice");
    }
    swaps.push_back(s);
  }
  return swaps;
}

// --respawn NODE[=N]: the nodes to restart, and how many times each at most.
std::map<std::string, int> respawn_limits(const std::vector<std::string>& asked) {
  std::map<std::string, int> limits;
  for (const auto& a : asked) {
    const auto eq = a.find('=');
    const std::string node = a.substr(0, eq);
    if (node != "reel-controller" && node != "crawler") {
      throw std::runtime_error("--respawn " + a +
                               ": only reel-controller and crawler are restarted (the plant is the time "
                               "master, a new one would be a new run; a new recorder would start a new file)");
    }
    int n = 3;
    if (eq != std::string::npos) {
      try {
        n = std::stoi(a.substr(eq + 1));
      } catch (const std::exception&) {
        n = -1;
      }
      if (n < 1) throw std::runtime_error("--respawn " + a + ": expected NODE or NODE=N with N >= 1");
    }
    limits[node] = n;
  }
  return limits;
}

// The per-instance telemetry topics (keyed: one instance per segment or body): the same values
// as tecs/SensorFrame; recorded only with --record-instances.
//! Whether a CSV file holds a row after its header (a run's first tick is written).
bool csv_has_a_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  return std::getline(in, line) && std::getline(in, line) && !line.empty();
}

bool per_instance_topic(const dds::TopicInfo& t) { return t.profile == dds::QosProfile::telemetry && t.descriptor->m_nkeys > 0; }

struct Child {
  std::string node;
  pid_t pid = 0;
  std::vector<std::string> argv;
  bool running = true;
  int status = 0;
  bool forced = false;  // still running at the end of the grace period: sent SIGTERM
  int respawns = 0;
};

fs::path self_dir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

// The signal's description ("Killed", "Segmentation fault"): glibc's sigdescr_np, which, unlike
// strsignal, keeps no buffer that another thread could overwrite.
std::string signal_description(int signal) {
  const char* text = sigdescr_np(signal);
  return text != nullptr ? text : "signal " + std::to_string(signal);
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" + signal_description(WTERMSIG(status)) + ")";
  return "status " + std::to_string(status);
}

pid_t spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  args.reserve(argv.size());
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::generic_category().message(rc));
  return pid;
}

std::string quoted(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Every node's health report (OUT/rate_groups/NODE.json) into rate_group.json, under `nodes`.
void gather_rate_groups(const fs::path& out) {
  const fs::path rate_group = out / "rate_group.json";
  std::ifstream in(rate_group);
  if (!in) return;  // the plant did not get as far as writing it: its own message says why
  nlohmann::json rg = nlohmann::json::parse(in, nullptr, false);
  in.close();
  if (rg.is_discarded()) return;
  std::error_code no_matter;
  for (const auto& entry : fs::directory_iterator(out / "rate_groups", no_matter)) {
    std::ifstream node_in(entry.path());
    const nlohmann::json node = nlohmann::json::parse(node_in, nullptr, false);
    if (!node.is_discarded() && node.contains("node")) rg["nodes"][node["node"].get<std::string>()] = node;
  }
  core::write_text_file_atomically(rate_group, rg.dump(2) + "\n");
}

// The plant's record of its handovers (rate_group.json), for launch.json.
nlohmann::json handovers_of(const fs::path& rate_group) {
  std::ifstream in(rate_group);
  if (!in) return nlohmann::json::array();
  const nlohmann::json rg = nlohmann::json::parse(in, nullptr, false);
  return !rg.is_discarded() && rg.contains("handovers") ? rg["handovers"] : nlohmann::json::array();
}

// After a real-time run: each rate group's health from rate_group.json, a line each, and where
// late commands or slips came from on a VM, if the pollers were not on.
void report_real_time(const fs::path& rate_group, bool idle_poll) {
  std::ifstream in(rate_group);
  if (!in) return;
  const nlohmann::json rg = nlohmann::json::parse(in, nullptr, false);
  if (rg.is_discarded() || !rg.contains("period_error_ns")) return;
  auto line = [](const nlohmann::json& g) {
    const auto& e = g["period_error_ns"];
    char text[256];
    std::snprintf(text, sizeof text, "period error median %.1f us, p99 %.1f us, max %.1f us", e.value("median", 0.0) * 1e-3,
                  e.value("p99", 0.0) * 1e-3, e.value("max", 0.0) * 1e-3);
    return std::string(text);
  };
  const auto late = rg.value("late_commands", 0), overruns = rg.value("overruns", 0);
  exec::log::info("real time ({}): {} ticks, {} late commands, {} overruns; {} ({})", rg.value("scheduling", std::string("?")),
                  rg.value("ticks", 0), late, overruns, line(rg), rate_group.string());
  bool late_anywhere = late > 0 || overruns > 0;
  const nlohmann::json nodes = rg.value("nodes", nlohmann::json::object());
  for (const auto& [name, g] : nodes.items()) {
    if (name == "plant" || !g.contains("period_error_ns")) continue;
    exec::log::info("  {}: {} cycles, {} late inputs, {} held, {} slips; {}", name, g.value("cycles", 0), g.value("late_inputs", 0),
                    g.value("held_commands", 0), g.value("slips", 0), line(g));
    late_anywhere = late_anywhere || g.value("late_inputs", 0) > 0 || g.value("slips", 0) > 0;
  }
  if (late_anywhere && !idle_poll) {
    exec::log::info(
        "on a VM most late commands and overruns come from idle vCPUs halting between ticks: "
        "--idle-poll (with --rt-priority N) removes them (docs/dds.md, real time)");
  }
}

// What a launch starts, decided before anything starts.
struct LaunchPlan {
  core::Scenario scenario;
  fs::path out;
  std::uint32_t domain = 0;
  std::string partition;
  std::map<std::string, std::string> cpus;
  std::vector<std::pair<std::string, std::vector<std::string>>> nodes;  // node and its command line, in start order
  std::vector<std::string> without;
  std::map<std::string, int> respawn;
  bool standby = false;
  bool plant_records = false;      // the plant records in process (ours)
  bool recorder_process = false;   // a tecs-recorder node records (the plant is not ours)
  std::optional<HostsFile> hosts;  // --hosts: the hosts, made as network namespaces tecs-TAG-HOST
  std::string host_tag;            // TAG
};

void check_options(const LaunchOptions& opt) {
  for (const auto& w : opt.without) {
    if (std::find(kNodes.begin(), kNodes.end(), w) == kNodes.end()) {
      throw std::runtime_error("--without " + w + ": no such node (nodes: plant, reel-controller, crawler)");
    }
  }
  if (opt.mode != "realtime") {
    // A lockstep run keeps both CPUs busy on its own: under SCHED_FIFO it would hold them
    // against everything else but the kernel's real-time throttling, and it ran slower so
    // (docs/dds.md, speed); the pollers slow it too.
    if (opt.rt_priority != 0) throw std::runtime_error("--rt-priority is for --mode realtime (this run is " + opt.mode + ")");
    if (opt.idle_poll) {
      throw std::runtime_error("--idle-poll is for --mode realtime (this run is " + opt.mode +
                               "): in lockstep it slows the loop (docs/dds.md)");
    }
  }
  for (const auto& n : opt.standby) {
    if (n != "reel-controller") throw std::runtime_error("--standby " + n + ": only the reel-controller has a hot standby");
  }
  if (opt.record_every < 1) throw std::runtime_error("--record-every " + std::to_string(opt.record_every) + ": expected N >= 1");
}

// The topics a launch records: --record-topics, or every one but the per-instance telemetry
// (unless --record-instances).
std::vector<std::string> recorded_topics(const LaunchOptions& opt) {
  if (!opt.record_topics.empty()) return opt.record_topics;
  std::vector<std::string> topics;
  for (const auto& t : dds::all_topics()) {
    if (opt.record_instances || !per_instance_topic(t)) topics.push_back(t.name);
  }
  return topics;
}

// What every node is given of the DDS run besides domain and partition: --dds-config, and
// --secure with the keystore's absolute path (each node's --identity defaults to its own name).
std::vector<std::string> dds_arguments(const LaunchOptions& opt) {
  std::vector<std::string> a;
  if (!opt.dds_config.empty()) a.insert(a.end(), {"--dds-config", opt.dds_config});
  if (!opt.keystore.empty()) a.insert(a.end(), {"--secure", fs::absolute(opt.keystore).string()});
  return a;
}

// With --secure, every node's credentials are checked before any node starts: a missing,
// expired or wrongly signed file is named with its node here, not in a node's log later.
void check_credentials(const LaunchOptions& opt, const LaunchPlan& plan) {
  if (opt.keystore.empty()) return;
  std::set<std::string> identities;
  const std::set<std::string> without(plan.without.begin(), plan.without.end());
  for (const auto& [node, argv] : plan.nodes) {
    if (without.count(node)) continue;  // yours: it may run with an identity of its own
    const bool controller = node.rfind("reel-controller", 0) == 0;
    identities.insert(controller ? "reel-controller" : node);
  }
  for (const std::string& identity : identities) security::node_credentials(opt.keystore, identity);
}

// --hosts: every node runs in its host's namespace (ip netns exec), with that host's Cyclone
// configuration (OUT/dds/HOST.xml, written by write_host_configs).
void place_on_hosts(const LaunchOptions& opt, LaunchPlan& plan) {
  if (!opt.dds_config.empty())
    throw std::runtime_error("--hosts and --dds-config: each host gets a configuration of its own; give one of them");
  if (opt.live_port > 0)
    throw std::runtime_error("--hosts and --live: the live view's port would be inside the plant's host; run tecs bridge yourself");
  plan.hosts = load_hosts(opt.hosts);
  plan.host_tag = std::to_string(getpid());
  const std::string ip = ip_tool();
  for (auto& [node, argv] : plan.nodes) {
    const Host& host = host_of(*plan.hosts, node);
    std::vector<std::string> placed = {ip, "netns", "exec", NetworkHosts::netns(plan.host_tag, host.name)};
    placed.insert(placed.end(), argv.begin(), argv.end());
    placed.insert(placed.end(), {"--dds-config", (plan.out / "dds" / (host.name + ".xml")).string()});
    argv = std::move(placed);
  }
}

void write_host_configs(const LaunchPlan& plan) {
  dds::HostNetwork network{kHostInterface, {}};
  for (const auto& h : plan.hosts->hosts) network.peers.push_back(h.address);
  fs::create_directories(plan.out / "dds");
  for (const auto& h : plan.hosts->hosts) std::ofstream(plan.out / "dds" / (h.name + ".xml")) << dds::host_config_xml(network);
}

LaunchPlan plan_launch(const LaunchOptions& opt) {
  check_options(opt);
  LaunchPlan plan;
  plan.scenario = core::load_scenario(opt.scenario);  // refuse a bad scenario before anything starts
  const bool has_crawler = plan.scenario.crawler_index().has_value();
  const std::set<std::string> without(opt.without.begin(), opt.without.end());
  plan.without = opt.without;
  plan.standby = !opt.standby.empty();
  plan.respawn = respawn_limits(opt.respawn);
  const std::vector<Swap> swaps = parse_swaps(opt.swaps, plan.standby);
  std::size_t swapped_in = 0;
  for (const auto& sw : swaps) swapped_in += sw.controller.empty() ? 0 : 1;
  const std::uint64_t run_id = static_cast<std::uint64_t>(getpid()) * 1000003ULL +
                               static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count() % 1000003);
  plan.domain = opt.domain != 0 ? opt.domain : dds::domain_for_run(run_id);
  plan.partition = !opt.partition.empty() ? opt.partition : "tecs-" + std::to_string(getpid()) + "-" + std::to_string(run_id % 1000003);
  plan.cpus = node_placement(opt.pin, opt.cpu, exec::available_cpus());
  plan.out = opt.out.empty() ? fs::path("out") / plan.scenario.name : fs::path(opt.out);
  plan.plant_records = !opt.no_record && opt.recorder == "plant" && !without.count("plant");
  plan.recorder_process = !opt.no_record && !plan.plant_records;
  const bool record = plan.plant_records || plan.recorder_process;
  const fs::path bin = self_dir();
  const fs::path logs = plan.out / "logs";
  const std::vector<std::string> topics = recorded_topics(opt);

  std::vector<std::string> common = {opt.scenario,
                                     "--domain",
                                     std::to_string(plan.domain),
                                     "--partition",
                                     plan.partition,
                                     "--peer-timeout",
                                     std::to_string(opt.peer_timeout_s),
                                     "--log-level",
                                     exec::log::console_level_name()};
  const std::vector<std::string> dds = dds_arguments(opt);
  common.insert(common.end(), dds.begin(), dds.end());
  // node: plant, reel-controller, reel-controller-standby, reel-controller-X (swapped in; the
  // binary of reel-controller), crawler.
  auto swap_of = [&](const std::string& node) -> const Swap* {
    for (const auto& sw : swaps) {
      if (!sw.controller.empty() && sw.source == node) return &sw;
    }
    return nullptr;
  };
  auto plant_argv = [&](std::vector<std::string>& a) {
    a.insert(a.end(), {"--out", plan.out.string(), "--mode", opt.mode});
    // SensorFrame readers before the first tick: the reel controller (and its standby), the
    // crawler planner (also when left out: their replacements read it too) and the recording.
    if (record || plan.standby || swapped_in > 0) {
      a.insert(a.end(),
               {"--expect-peers", std::to_string(1 + (plan.standby ? 1 : 0) + swapped_in + (has_crawler ? 1 : 0) + (record ? 1 : 0))});
    }
    for (const auto& sw : swaps) a.insert(a.end(), {"--handover", std::to_string(sw.tick) + ":" + sw.source});
    if (record && opt.record_instances) a.insert(a.end(), {"--expect-instance-readers", "1"});
    if (plan.standby) a.insert(a.end(), {"--standby-source", kStandbySource});
    a.insert(a.end(),
             {"--handover-timeout", std::to_string(opt.handover_timeout_s), "--failover-ticks", std::to_string(opt.failover_ticks)});
    if (plan.plant_records) {
      a.insert(a.end(), {"--record", (plan.out / "recording.mcap").string(), "--record-every", std::to_string(opt.record_every)});
      a.emplace_back("--record-topics");
      a.insert(a.end(), topics.begin(), topics.end());
      if (plan.cpus.count("recorder")) a.insert(a.end(), {"--record-cpus", plan.cpus.at("recorder")});
    }
  };
  auto node_argv = [&](const std::string& node) {
    const Swap* swap = swap_of(node);
    const std::string binary = node == kStandbySource || swap ? "reel-controller" : node;
    std::vector<std::string> a = {(bin / ("tecs-" + binary)).string()};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), {"--log-file", (logs / (node + ".log")).string()});
    if (node == "plant") plant_argv(a);
    if (swap) {
      a.insert(a.end(), {"--controller", swap->controller, "--source", node, "--from-tick", std::to_string(swap->tick)});
    } else if (binary == "reel-controller" && !opt.controller.empty()) {
      a.insert(a.end(), {"--controller", opt.controller});
    }
    if (node == kStandbySource) a.emplace_back("--standby");
    if (node == "crawler") a.insert(a.end(), {"--state-file", (plan.out / "state" / "crawler.state").string()});
    const std::string placed = node == kStandbySource ? "reel-controller" : node;
    if (plan.cpus.count(placed)) a.insert(a.end(), {"--cpus", plan.cpus.at(placed)});
    if (runs_in_background(opt.pin, node)) a.emplace_back("--sched-batch");
    a.insert(a.end(), {"--health-report", (plan.out / "rate_groups" / (node + ".json")).string()});
    if (opt.rt_priority != 0) a.insert(a.end(), {"--rt-priority", std::to_string(opt.rt_priority)});
    return a;
  };
  std::vector<std::string> nodes = kNodes;
  if (plan.standby) nodes.insert(nodes.begin() + 2, kStandbySource);
  for (const auto& sw : swaps) {
    if (!sw.controller.empty()) nodes.insert(nodes.end() - 1, sw.source);
  }
  for (const auto& node : nodes) {
    if (node == "crawler" && !has_crawler) continue;
    plan.nodes.emplace_back(node, node_argv(node));
  }
  if (plan.recorder_process) {
    std::vector<std::string> a = {(bin / "tecs-recorder").string(),
                                  "--domain",
                                  std::to_string(plan.domain),
                                  "--partition",
                                  plan.partition,
                                  "--out",
                                  (plan.out / "recording.mcap").string(),
                                  "--wait-for",
                                  "tecs/ActuatorCommand=" + std::to_string(1 + (plan.standby ? 1 : 0) + swapped_in),
                                  "--first-tick",
                                  "0",
                                  "--record-every",
                                  std::to_string(opt.record_every),
                                  "--log-level",
                                  exec::log::console_level_name(),
                                  "--log-file",
                                  (logs / "recorder.log").string()};
    if (has_crawler) a.insert(a.end(), {"--wait-for", "tecs/Guidance"});
    if (opt.mode == "lockstep") a.emplace_back("--commands-every-tick");
    a.emplace_back("--topics");
    a.insert(a.end(), topics.begin(), topics.end());
    a.insert(a.end(), dds.begin(), dds.end());
    if (plan.cpus.count("recorder")) a.insert(a.end(), {"--cpus", plan.cpus.at("recorder")});
    plan.nodes.emplace_back("recorder", a);
  }
  if (opt.live_port > 0) {
    plan.nodes.emplace_back(
        "bridge", std::vector<std::string>{(bin / "tecs").string(), "bridge", "--domain", std::to_string(plan.domain), "--partition",
                                           plan.partition, "--port", std::to_string(opt.live_port), "--log-level",
                                           exec::log::console_level_name(), "--log-file", (logs / "bridge.log").string()});
    plan.nodes.back().second.insert(plan.nodes.back().second.end(), dds.begin(), dds.end());
  }
  check_credentials(opt, plan);
  if (!opt.hosts.empty()) place_on_hosts(opt, plan);
  return plan;
}

// A former run's files in the output folder are never taken for this one's.
void prepare_output(const fs::path& out) {
  fs::create_directories(out);
  std::error_code no_matter;
  fs::remove(out / "rate_group.json", no_matter);
  fs::remove(out / "recording.mcap", no_matter);
  fs::remove(out / "recording.json", no_matter);
  fs::remove(out / "timeseries.csv", no_matter);              // a cut counts from this run's first row, not an old one
  for (const char* dir : {"rate_groups", "state", "logs"}) {  // the planner's state: never resumed by a new run
    fs::remove_all(out / dir, no_matter);
    fs::create_directories(out / dir);
  }
}

// The recording's account (recording.json): a line when it lost samples.
bool recording_lost(const fs::path& out) {
  std::ifstream in(out / "recording.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return !j.is_discarded() && j.value("lost", 0) > 0;
}

// Starts the nodes and watches them to the end of the run: restarts what may be restarted,
// goes on when a backed controller dies, stops the rest when the plant ends or a node dies.
int supervise(const LaunchPlan& plan, nlohmann::json& launch_record) {
  const std::set<std::string> without(plan.without.begin(), plan.without.end());
  std::vector<Child> children;
  for (const auto& [node, argv] : plan.nodes) {
    if (without.count(node)) {
      exec::log::info("without {}: start your own on the same topics, e.g.\n  {}", node, quoted(argv));
      launch_record["without"].push_back(node);
      continue;
    }
    children.push_back({node, spawn(argv), argv});
    launch_record["nodes"][node] = {{"pid", children.back().pid}, {"command", quoted(argv)}};
  }
  core::write_text_file_atomically(plan.out / "launch.json", launch_record.dump(2) + "\n");

  auto stop_all = [&](int sig) {
    for (auto& c : children) {
      if (c.running) kill(c.pid, sig);
    }
  };
  int exit_status = 0;
  bool stopping = false;
  auto stop_deadline = std::chrono::steady_clock::time_point::max();
  while (std::any_of(children.begin(), children.end(), [](const Child& c) { return c.running; })) {
    if (exec::stop_requested() && !stopping) {
      exec::log::warn("{}: stopping every node", signal_description(exec::stop_signal()));
      stop_all(SIGTERM);
      stopping = true;
      exit_status = 128 + exec::stop_signal();
      stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      for (auto& c : children) {
        if (c.pid != pid) continue;
        c.running = false;
        c.status = status;
        launch_record["nodes"][c.node]["exit"] = describe(status);
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (c.forced && c.node == "recorder" && !exec::stop_requested() && exit_status == 0) {
          // It had not seen the final tick: the recording ends early, and its tail is not even
          // counted as lost (the recorder cannot know how many ticks it missed).
          exec::log::error("the recorder had not caught up when it was stopped: {} ends before the final tick (see recording.json)",
                           (plan.out / "recording.mcap").string());
          exit_status = 1;
        }
        if (c.node == "plant" && WIFEXITED(status) && WEXITSTATUS(status) == 3) {
          exec::log::error("the run completed, but its recording lost samples: see {}", (plan.out / "recording.json").string());
          exit_status = 1;
          stopping = true;
          stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
          continue;
        }
        // A node that may be restarted is, while the run goes on (the plant waits for it).
        if (!stopping && !ok && plan.respawn.count(c.node) && c.respawns < plan.respawn.at(c.node)) {
          ++c.respawns;
          exec::log::warn("node {} (pid {}) died: {}; restarting it ({} of {})", c.node, c.pid, describe(status), c.respawns,
                          plan.respawn.at(c.node));
          const pid_t old_pid = c.pid;
          c.pid = spawn(c.argv);
          c.running = true;
          launch_record["respawns"].push_back({{"node", c.node}, {"pid", old_pid}, {"exit", describe(status)}, {"new_pid", c.pid}});
          launch_record["nodes"][c.node]["pid"] = c.pid;
          launch_record["nodes"][c.node].erase("exit");
          core::write_text_file_atomically(plan.out / "launch.json", launch_record.dump(2) + "\n");
          continue;
        }
        // The active reel controller, or its standby, may die: the plant fails over to (or goes on
        // without) the other, and the run goes on.
        const bool backed = plan.standby && (c.node == "reel-controller" || c.node == kStandbySource) &&
                            std::any_of(children.begin(), children.end(), [](const Child& o) {
                              return o.running && (o.node == "reel-controller" || o.node == kStandbySource);
                            });
        if (!stopping && !ok && backed) {
          exec::log::warn("node {} (pid {}) died: {}{}", c.node, c.pid, describe(status),
                          c.node == kStandbySource ? "; the active controller goes on without a standby"
                                                   : "; the plant fails over to " + std::string(kStandbySource));
          continue;
        }
        if (!stopping && (!ok || c.node == "plant")) {
          if (!ok) {
            exec::log::error("node {} (pid {}) died: {}; stopping the run", c.node, c.pid, describe(status));
            exit_status = 1;
          }
          // The plant finished (or a node died): the others stop on the final tick; give them a moment.
          stopping = true;
          stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(ok ? 5 : 1);
          if (!ok) stop_all(SIGTERM);
        } else if (!ok && exit_status == 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 2)) {
          exec::log::error("node {} (pid {}) ended: {}", c.node, c.pid, describe(status));
          exit_status = 1;
        }
      }
      continue;
    }
    if (stopping && std::chrono::steady_clock::now() > stop_deadline) {
      stop_all(SIGTERM);
      stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      for (auto& c : children) {
        if (!c.running) continue;
        exec::log::warn("node {} (pid {}) did not stop; sent SIGTERM", c.node, c.pid);
        c.forced = true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return exit_status;
}

int launch(const LaunchOptions& opt) {
  const LaunchPlan plan = plan_launch(opt);
  prepare_output(plan.out);
  const exec::StopOnSignal stop_on_signal;
  nlohmann::json launch_record = {{"scenario", opt.scenario}, {"domain", plan.domain}, {"partition", plan.partition}, {"mode", opt.mode}};
  if (!plan.cpus.empty()) launch_record["cpus"] = plan.cpus;
  if (opt.rt_priority != 0) launch_record["rt_priority"] = opt.rt_priority;
  if (!opt.keystore.empty()) launch_record["secure"] = fs::absolute(opt.keystore).string();
  std::optional<NetworkHosts> hosts;  // deleted after the run, whatever its end
  if (plan.hosts) {
    write_host_configs(plan);
    // The cuts count from the run's first tick: the plant's first row of timeseries.csv (each
    // row is flushed as written), when the plant is ours.
    const fs::path first_rows = plan.out / "timeseries.csv";
    std::function<bool()> started;
    if (std::find(plan.without.begin(), plan.without.end(), "plant") == plan.without.end()) {
      started = [first_rows] { return csv_has_a_row(first_rows); };
    }
    hosts.emplace(*plan.hosts, plan.host_tag, started);
    for (const auto& h : plan.hosts->hosts) {
      launch_record["hosts"][h.name] = {{"address", h.address}, {"nodes", h.nodes}, {"netns", NetworkHosts::netns(plan.host_tag, h.name)}};
    }
  }
  std::optional<IdlePollers> pollers;
  if (opt.idle_poll) {
    const std::vector<int> poll_cpus = exec::available_cpus();
    pollers.emplace(poll_cpus);
    launch_record["idle_poll_cpus"] = poll_cpus;
  }
  exec::log::info("{} on DDS domain {}, partition {} ({}{}); node logs in {}", plan.scenario.name, plan.domain, plan.partition, opt.mode,
                  opt.keystore.empty() ? "" : ", DDS Security with keystore " + opt.keystore, (plan.out / "logs").string());
  int exit_status = supervise(plan, launch_record);
  if (hosts) {
    for (const auto& h : plan.hosts->hosts) {
      const std::uint64_t dropped = hosts->dropped(h.name);
      launch_record["hosts"][h.name]["dropped_datagrams"] = dropped;
      if (dropped > 0) exec::log::info("host {}: {} datagrams dropped on its link", h.name, dropped);
    }
  }
  const bool record = plan.plant_records || plan.recorder_process;
  if (record && exit_status == 0 && recording_lost(plan.out)) exit_status = 1;
  gather_rate_groups(plan.out);
  launch_record["handovers"] = handovers_of(plan.out / "rate_group.json");
  core::write_text_file_atomically(plan.out / "launch.json", launch_record.dump(2) + "\n");
  if (opt.mode == "realtime" && std::find(opt.without.begin(), opt.without.end(), "plant") == opt.without.end()) {
    report_real_time(plan.out / "rate_group.json", opt.idle_poll);
  }
  const std::string what = fmt::format("{}; output: {} (timeseries.csv, summary.json, rate_group.json, launch.json, logs/{})",
                                       exit_status == 0 ? "completed" : "ended with errors", plan.out.string(),
                                       record ? ", recording.mcap, recording.json" : "");
  if (exit_status == 0) {
    exec::log::info("{}", what);
  } else {
    exec::log::error("{}", what);
  }
  return exit_status;
}

}  // namespace

CommandRunner add_launch_command(CLI::App& app) {
  auto opt = std::make_shared<LaunchOptions>();
  auto* cmd = app.add_subcommand("launch",
                                 "Run a scenario through the multi-process DDS stack (plant, reel controller, crawler\n"
                                 "planner) on a private domain, loopback only unless --dds-config says otherwise.\n"
                                 "Example: tecs launch scenarios/crawl_1km_to_5km.yaml --out out/crawl\n"
                                 "         tecs launch scenarios/station_keeping.yaml --without reel-controller");
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "Output folder (default out/<scenario name>)");
  cmd->add_option("--without", opt->without, "Leave a node out (plant, reel-controller, crawler); repeatable");
  cmd->add_option("--mode", opt->mode, "lockstep (deterministic) or realtime (paced at the control rate)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  cmd->add_option("--dds-config", opt->dds_config, "Cyclone DDS configuration file (default: built-in, loopback only)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--secure", opt->keystore,
                  "Run with DDS Security: every node authenticated by its identity in this keystore and allowed only its own "
                  "topics, data encrypted (tecs security init DIR; docs/dds.md, Security)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--hosts", opt->hosts,
                  "Run each node on its own host: the file names hosts, their addresses and nodes; here they are network "
                  "namespaces made for the run and deleted after it (needs root; docs/dds.md, Network)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--domain", opt->domain, "DDS domain id of the run, 1-230 (default: one of its own)")->check(CLI::Range(1, 230));
  cmd->add_option("--partition", opt->partition, "DDS partition of the run (default: one of its own, tecs-PID-N)");
  cmd->add_option("--controller", opt->controller, "Reel controller implementation for the reel-controller node");
  cmd->add_option("--peer-timeout", opt->peer_timeout_s, "Seconds a silent peer is waited for")->check(CLI::PositiveNumber);
  cmd->add_flag("--no-record", opt->no_record, "Do not record the run (default: every topic to OUT/recording.mcap)");
  cmd->add_flag("--record-instances", opt->record_instances,
                "Record the per-instance telemetry topics too (SegmentTelemetry, AccelSample, NavSample: what "
                "tecs/SensorFrame carries, one sample per segment or body; about twice the recorder's cost)");
  cmd->add_option("--recorder", opt->recorder,
                  "Who records: plant (in the plant process, off its hot path; default) or process (a tecs-recorder node, "
                  "always so when the plant is left out)")
      ->check(CLI::IsMember({"plant", "process"}));
  cmd->add_option("--live", opt->live_port,
                  "PORT: serve the run live to Foxglove Studio on ws://localhost:PORT (a tecs bridge node; Foxglove's default "
                  "port is 8765)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--record-topics", opt->record_topics, "Topics to record (default: every topic but the per-instance telemetry)");
  cmd->add_option("--record-every", opt->record_every,
                  "Of the per-tick topics (telemetry, commands, guidance) record every Nth tick only (long runs)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--pin", opt->pin,
                "Pin the nodes to CPUs: the plant and the recording thread on the last CPU; the reel controller and the "
                "crawler (under SCHED_BATCH, yielding to the controller) on the one before (the fastest lockstep layout on "
                "two CPUs)");
  cmd->add_option("--cpu", opt->cpu, "NODE=CPUS: run a node on these CPUs (e.g. plant=1, recorder=0,1); repeatable, over --pin");
  cmd->add_option("--rt-priority", opt->rt_priority,
                  "Real time: run the plant, reel controller and crawler (every thread) under SCHED_FIFO at this priority, "
                  "1-99 (needs CAP_SYS_NICE); the recorder stays at the default")
      ->check(CLI::Range(exec::kMinRtPriority, exec::kMaxRtPriority));
  cmd->add_option("--standby", opt->standby,
                  "Back a node with a hot standby (reel-controller): a second one that computes every tick, applied only if "
                  "the first is lost (its command line carries --standby)");
  cmd->add_option("--swap", opt->swaps,
                  "TICK:CONTROLLER: from that tick apply another reel controller: an implementation (started as source "
                  "reel-controller-CONTROLLER, activated on that tick's frame) or a source already in the run; repeatable. "
                  "tecs run --swap is its in-process twin; tecs swap does it to a running stack");
  cmd->add_option("--respawn", opt->respawn,
                  "NODE or NODE=N: restart the node (reel-controller, crawler) when it dies, at most N times (default 3); "
                  "repeatable");
  cmd->add_option("--handover-timeout", opt->handover_timeout_s,
                  "Lockstep: seconds a controller handed over to may take to answer before the previous one goes on")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--failover-ticks", opt->failover_ticks,
                  "Real time: ticks the active controller may miss in a row before its standby takes over")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--idle-poll", opt->idle_poll,
                "Real time: keep every CPU busy at idle priority (SCHED_IDLE spinners) while the run lasts, so that a "
                "vCPU never halts between ticks; costs every CPU");
  return [opt] { return launch(*opt); };
}

}  // namespace tecs::apps
