#pragma once
// A launch decided before anything starts: every node of the run with its exact command line
// (one function per node kind: node_command_lines.hpp), where it runs, what the supervisor does
// when it ends (its policy), the run's domain and partition, what is recorded. A bad option, a
// bad scenario, a bad hosts file or missing credentials are refused here, naming what and where.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tecs/core/scenario.hpp"
#include "tecs/launch/launch_options.hpp"
#include "tecs/launch/network_hosts.hpp"
#include "tecs/launch/swap_spec.hpp"

namespace tecs::launch {

//! What the supervisor does when a node ends (supervisor.hpp).
struct NodePolicy {
  int respawns = 0;                //!< restarts allowed when it dies (--respawn)
  bool time_master = false;        //!< its end, even a clean one, ends the run (the plant)
  std::vector<std::string> peers;  //!< while one of these runs, its death leaves the run going (a standby pair)
};

//! One node of the run.
struct PlannedNode {
  std::string name;  //!< plant, reel-controller, reel-controller-standby, reel-controller-X, crawler, recorder, bridge
  std::vector<std::string> argv;
  NodePolicy policy;
  bool left_out = false;  //!< --without: not started; its command line is for the user's own
};

struct LaunchPlan {
  core::Scenario scenario;
  std::string scenario_file;
  std::filesystem::path out;
  dds::TimeMode mode = dds::TimeMode::lockstep;
  std::uint32_t domain = 0;
  std::string partition;
  std::map<std::string, std::string> cpus;  //!< node -> CPU list (--pin, --cpu)
  std::vector<PlannedNode> nodes;           //!< in start order
  std::vector<Swap> swaps;
  bool plant_records = false;      //!< the plant records in process (ours)
  bool recorder_process = false;   //!< a tecs-recorder node records (the plant is not ours)
  std::optional<HostsFile> hosts;  //!< --hosts: the hosts, made as network namespaces tecs-TAG-HOST
  std::string host_tag;            //!< TAG
  std::string keystore;            //!< absolute, with --secure
  double match_timeout_s = 30.0;   //!< how long the nodes wait for their peers at start-up [s]

  bool records() const { return plant_records || recorder_process; }
  bool left_out(const std::string& node) const;
  const PlannedNode* find(const std::string& node) const;
};

//! What a plan takes from the launcher's process: where the node binaries are, a number that
//! makes the run's own domain and partition (pid and time), the hosts' tag (pid).
struct LaunchContext {
  std::filesystem::path bin_dir;
  std::uint64_t run_id = 0;
  std::string host_tag;
  std::vector<int> available_cpus;
  //! This process's: its pid, the time, /proc/self/exe's folder, the CPUs it may use.
  static LaunchContext of_this_process();
};

//! Throws std::runtime_error (or core::ScenarioError) naming the option, file or node at fault.
LaunchPlan plan_launch(const LaunchOptions& options, const LaunchContext& context);

//! --respawn NODE[=N]: the nodes to restart, and how many times each at most (3 by default).
std::map<std::string, int> respawn_limits(const std::vector<std::string>& asked);

}  // namespace tecs::launch
