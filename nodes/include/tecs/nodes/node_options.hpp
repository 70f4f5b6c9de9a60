#pragma once
// What every TECS node process takes on its command line: the scenario (a file, or the run's
// tecs/Scenario topic), the DDS domain and partition of the run, the DDS configuration, how
// long a silent peer is waited for, where its rate group's health report goes, and where and
// at what priority the process runs.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tecs/core/scenario.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/domain.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::nodes {

//! The DDS run a node or a tool joins: --domain, --partition, --dds-config, and with DDS
//! Security --secure and --identity.
struct DdsRun {
  std::uint32_t domain = 0;
  std::string partition;
  std::optional<std::string> config;    //!< Cyclone DDS configuration file; none: the built-in one (loopback only)
  std::optional<std::string> keystore;  //!< --secure DIR: run authenticated, with this keystore's identity (docs/dds.md, Security)
  std::string identity;                 //!< --identity: the keystore's node to be (set the node's own name before add_dds_options)
};

//! The run's domain and this process's participant in it. With --secure, the identity's
//! credentials are checked first (tecs::security): a missing, expired or wrongly signed file is
//! an error naming the node and the file, before the process joins.
dds::Domain join_run(const DdsRun& run);

struct NodeOptions {
  std::string scenario_path;  //!< empty: configure from the run's tecs/Scenario topic
  DdsRun dds;
  double peer_timeout_s = 10.0;   //!< a peer silent this long is lost [s]
  double match_timeout_s = 30.0;  //!< peers not matched within this at start-up [s]
  std::string health_report;      //!< write the rate group's health here as JSON at the end (empty: not written)
  std::vector<int> cpus;          //!< run on these CPUs only (empty: wherever the OS puts it)
  int rt_priority = 0;            //!< SCHED_FIFO priority of the whole process (0: the default policy)
  bool sched_batch = false;       //!< the whole process under SCHED_BATCH (yields to the nodes it shares a CPU with)
  exec::log::Options log;         //!< --log-level, --log-file
};

//! Adds the common options to a node's CLI11 app; --cpus and --rt-priority are applied as they
//! are parsed, before the node makes its DDS participant (and so its threads).
//! identity: the keystore's name for the node (--identity's default, with --secure).
//! scenario_required: the plant's scenario is a file; the others may take the topic's.
void add_node_options(CLI::App& app, NodeOptions& options, const std::string& identity, bool scenario_required = true);
//! --domain, --partition and --dds-config into `run`; `whose` says what they name ("of the run",
//! "to publish on"); required: --domain and --partition must be given. Also --secure and
//! --identity, whose default is `identity` (the keystore's name for this node or tool).
void add_dds_options(CLI::App& app, DdsRun& run, const std::string& identity, const std::string& whose = "of the run",
                     bool required = true);
//! --log-level and --log-file (tecs::exec::log), for a node or a command.
void add_log_options(CLI::App& app, exec::log::Options& options);
//! --mode lockstep|realtime into `mode` (dds::TimeMode); `what`: the option's help.
CLI::Option* add_time_mode_option(CLI::App& app, dds::TimeMode& mode, const std::string& what);
//! --cpus alone (the recorder's), applied as it is parsed.
void add_cpus_option(CLI::App& app, std::vector<int>& cpus);

}  // namespace tecs::nodes
