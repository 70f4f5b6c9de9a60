#include "tecs/launch/launch_plan.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include <unistd.h>

#include "tecs/core/node_names.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/dds/domain.hpp"
#include "tecs/exec/cpu_placement.hpp"
#include "tecs/launch/node_command_lines.hpp"
#include "tecs/launch/node_placement.hpp"
#include "tecs/security/credentials.hpp"

namespace tecs::launch {

namespace {

namespace fs = std::filesystem;
namespace names = core::names;

const std::vector<std::string_view> kNodes = {names::kPlant, names::kReelController, names::kCrawler};

bool is_one_of(const std::vector<std::string_view>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

void check_options(const LaunchOptions& opt) {
  for (const auto& w : opt.without) {
    if (!is_one_of(kNodes, w)) throw std::runtime_error("--without " + w + ": no such node (nodes: plant, reel-controller, crawler)");
  }
  if (opt.mode != dds::TimeMode::realtime) {
    // A lockstep run keeps both CPUs busy on its own: under SCHED_FIFO it would hold them
    // against everything else but the kernel's real-time throttling, and it ran slower so
    // (docs/dds.md, speed); the pollers slow it too.
    const std::string mode(dds::to_string(opt.mode));
    if (opt.rt_priority != 0) throw std::runtime_error("--rt-priority is for --mode realtime (this run is " + mode + ")");
    if (opt.idle_poll) {
      throw std::runtime_error("--idle-poll is for --mode realtime (this run is " + mode +
                               "): in lockstep it slows the loop (docs/dds.md)");
    }
  }
  for (const auto& n : opt.standby) {
    if (n != names::kReelController) throw std::runtime_error("--standby " + n + ": only the reel-controller has a hot standby");
  }
  if (opt.record_every < 1) throw std::runtime_error("--record-every " + std::to_string(opt.record_every) + ": expected N >= 1");
}

// With --secure, every node's credentials are checked before any node starts: a missing,
// expired or wrongly signed file is named with its node here, not in a node's log later.
void check_credentials(const LaunchPlan& plan) {
  if (plan.keystore.empty()) return;
  std::set<std::string> identities;
  for (const auto& n : plan.nodes) {
    if (n.left_out) continue;  // yours: it may run with an identity of its own
    identities.insert(names::is_reel_controller(n.name) ? std::string(names::kReelController) : n.name);
  }
  for (const std::string& identity : identities) security::node_credentials(plan.keystore, identity);
}

// --hosts: every node runs in its host's namespace (ip netns exec), with that host's Cyclone
// configuration (OUT/dds/HOST.xml, written when the hosts are made).
void place_on_hosts(const LaunchOptions& opt, const LaunchContext& context, LaunchPlan& plan) {
  if (!opt.dds_config.empty())
    throw std::runtime_error("--hosts and --dds-config: each host gets a configuration of its own; give one of them");
  if (opt.live_port > 0)
    throw std::runtime_error("--hosts and --live: the live view's port would be inside the plant's host; run tecs bridge yourself");
  plan.hosts = load_hosts(opt.hosts);
  plan.host_tag = context.host_tag;
  const std::string ip = ip_tool();
  for (auto& node : plan.nodes) {
    const Host& host = host_of(*plan.hosts, node.name);
    std::vector<std::string> placed = {ip, "netns", "exec", NetworkHosts::netns(plan.host_tag, host.name)};
    placed.insert(placed.end(), node.argv.begin(), node.argv.end());
    placed.insert(placed.end(), {"--dds-config", (plan.out / "dds" / (host.name + ".xml")).string()});
    node.argv = std::move(placed);
  }
}

// The run's nodes in start order: plant, reel-controller, its standby, the swapped-in
// controllers, the crawler planner (with a crawler), a recorder process, a live bridge.
std::vector<std::string> node_names(const LaunchOptions& opt, const LaunchPlan& plan) {
  std::vector<std::string> nodes = {std::string(names::kPlant), std::string(names::kReelController)};
  if (!opt.standby.empty()) nodes.emplace_back(names::kStandbyController);
  for (const auto& sw : plan.swaps) {
    if (!sw.implementation.empty()) nodes.push_back(sw.source);
  }
  if (plan.scenario.crawler_index()) nodes.emplace_back(names::kCrawler);
  if (plan.recorder_process) nodes.emplace_back(names::kRecorder);
  if (opt.live_port > 0) nodes.emplace_back(names::kBridge);
  return nodes;
}

std::vector<std::string> command_line_of(const CommandLineInputs& in, const std::string& node) {
  if (node == names::kPlant) return plant_command_line(in);
  if (node == names::kCrawler) return crawler_command_line(in);
  if (node == names::kRecorder) return recorder_command_line(in);
  if (node == names::kBridge) return bridge_command_line(in);
  return reel_controller_command_line(in, node);
}

// What the supervisor does when each node ends.
NodePolicy policy_of(const LaunchOptions& opt, const std::map<std::string, int>& respawn, const std::string& node) {
  NodePolicy p;
  if (auto r = respawn.find(node); r != respawn.end()) p.respawns = r->second;
  p.time_master = node == names::kPlant;
  if (!opt.standby.empty() && node == names::kReelController) p.peers = {std::string(names::kStandbyController)};
  if (!opt.standby.empty() && node == names::kStandbyController) p.peers = {std::string(names::kReelController)};
  return p;
}

// The run's own domain and partition, unless asked for.
void identify_run(const LaunchOptions& opt, const LaunchContext& context, LaunchPlan& plan) {
  plan.domain = opt.domain != 0 ? opt.domain : dds::domain_for_run(context.run_id);
  plan.partition = !opt.partition.empty() ? opt.partition : "tecs-" + context.host_tag + "-" + std::to_string(context.run_id % 1000003);
}

}  // namespace

bool LaunchPlan::left_out(const std::string& node) const {
  const PlannedNode* n = find(node);
  return n && n->left_out;
}

const PlannedNode* LaunchPlan::find(const std::string& node) const {
  for (const auto& n : nodes) {
    if (n.name == node) return &n;
  }
  return nullptr;
}

LaunchContext LaunchContext::of_this_process() {
  LaunchContext c;
  c.bin_dir = fs::read_symlink("/proc/self/exe").parent_path();
  c.run_id = static_cast<std::uint64_t>(getpid()) * 1000003ULL +
             static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count() % 1000003);
  c.host_tag = std::to_string(getpid());
  c.available_cpus = exec::available_cpus();
  return c;
}

std::map<std::string, int> respawn_limits(const std::vector<std::string>& asked) {
  std::map<std::string, int> limits;
  for (const auto& a : asked) {
    const auto eq = a.find('=');
    const std::string node = a.substr(0, eq);
    if (node != names::kReelController && node != names::kCrawler) {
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

namespace {

// --controller and every --swap's implementation must be a reel controller the nodes have:
// refused here, before any node starts or the output folder is touched.
void check_controllers(const LaunchOptions& opt, const std::vector<Swap>& swaps) {
  if (opt.known_controllers.empty()) return;
  const auto& known = opt.known_controllers;
  auto refuse = [&](const std::string& where, const std::string& name) {
    std::string names;
    for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
    throw std::invalid_argument(where + ": unknown reel controller '" + name + "' (known: " + names + ")");
  };
  if (!opt.controller.empty() && std::find(known.begin(), known.end(), opt.controller) == known.end())
    refuse("--controller", opt.controller);
  for (const Swap& sw : swaps) {
    if (!sw.implementation.empty() && std::find(known.begin(), known.end(), sw.implementation) == known.end()) {
      refuse("--swap " + std::to_string(sw.tick) + ":" + sw.implementation, sw.implementation);
    }
  }
}

}  // namespace

LaunchPlan plan_launch(const LaunchOptions& opt, const LaunchContext& context) {
  check_options(opt);
  LaunchPlan plan;
  plan.scenario = core::load_scenario(opt.scenario);  // refuse a bad scenario before anything starts
  plan.scenario_file = opt.scenario;
  plan.mode = opt.mode;
  const std::map<std::string, int> respawn = respawn_limits(opt.respawn);
  std::vector<std::string> sources = {std::string(names::kReelController)};
  if (!opt.standby.empty()) sources.emplace_back(names::kStandbyController);
  plan.swaps = parse_swaps(opt.swaps, sources);
  check_controllers(opt, plan.swaps);
  identify_run(opt, context, plan);
  plan.cpus = node_placement(opt.pin, opt.cpu, context.available_cpus);
  plan.out = opt.out.empty() ? fs::path("out") / plan.scenario.name : fs::path(opt.out);
  const bool plant_left_out = std::find(opt.without.begin(), opt.without.end(), names::kPlant) != opt.without.end();
  plan.plant_records = !opt.no_record && opt.recorder == RecorderKind::plant && !plant_left_out;
  plan.recorder_process = !opt.no_record && !plan.plant_records;
  if (!opt.keystore.empty()) plan.keystore = fs::absolute(opt.keystore).string();
  plan.match_timeout_s = opt.match_timeout_s;
  const CommandLineInputs in{opt, plan, context.bin_dir, recorded_topics(opt)};
  for (const auto& node : node_names(opt, plan)) {
    const bool left_out = std::find(opt.without.begin(), opt.without.end(), node) != opt.without.end();
    plan.nodes.push_back({node, command_line_of(in, node), policy_of(opt, respawn, node), left_out});
  }
  check_credentials(plan);
  if (!opt.hosts.empty()) place_on_hosts(opt, context, plan);
  return plan;
}

}  // namespace tecs::launch
