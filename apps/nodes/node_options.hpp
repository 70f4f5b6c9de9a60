#pragma once
// What every TECS node process takes on its command line: the scenario, the DDS domain and
// partition of the run, the DDS configuration, how long a silent peer is waited for, and where
// and at what priority the process runs.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tecs/core/scenario.hpp"

namespace tecs::nodes {

struct NodeOptions {
  std::string scenario_path;
  std::uint32_t domain = 0;
  std::string partition;
  std::optional<std::string> dds_config;
  double peer_timeout_s = 10.0;   //!< a peer silent this long is lost [s]
  double match_timeout_s = 30.0;  //!< peers not matched within this at start-up [s]
  std::vector<int> cpus;          //!< run on these CPUs only (empty: wherever the OS puts it)
  int rt_priority = 0;            //!< SCHED_FIFO priority of the whole process (0: the default policy)
};

//! Adds the common options to a node's CLI11 app; --cpus and --rt-priority are applied as they
//! are parsed, before the node makes its DDS participant (and so its threads).
void add_node_options(CLI::App& app, NodeOptions& options);
//! --cpus alone (the recorder's), applied as it is parsed.
void add_cpus_option(CLI::App& app, std::vector<int>& cpus);

//! The monotonic clock [ns].
std::int64_t monotonic_ns();

}  // namespace tecs::nodes
