// `tecs launch`: the multi-process stack on a private DDS domain and partition (tecs::launch:
// the plan, its supervision, its reports). Starts every node as its own process, waits until
// they are matched (the plant does that), runs the scenario to its end and stops them. Ctrl-C
// or SIGTERM stops the run cleanly (every node flushes its output). A node that dies ends the
// run with its name and exit status, and a non-zero status of the launcher. `--without NODE`
// leaves a node out so that another implementation — another binary, another host, a bench box —
// answers on the same topics. Every topic is recorded to OUT/recording.mcap unless --no-record:
// by the plant itself, off its hot path, or, when the plant is not ours (--without plant), by a
// tecs-recorder node. Each node logs to the terminal and to OUT/logs/NODE.log, and writes its
// rate group's health to OUT/rate_groups/NODE.json, gathered into rate_group.json (`nodes`).
#include <memory>
#include <string>

#include "commands.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/exec/real_time_priority.hpp"
#include "tecs/launch/launch_options.hpp"
#include "tecs/launch/launch_run.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/nodes/node_options.hpp"

namespace tecs::apps {

namespace {

// Where the run lives: DDS configuration, security, hosts, domain and partition.
void add_network_options(CLI::App& cmd, launch::LaunchOptions& opt) {
  cmd.add_option("--dds-config", opt.dds_config, "Cyclone DDS configuration file (default: built-in, loopback only)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--secure", opt.keystore,
                 "Run with DDS Security: every node authenticated by its identity in this keystore and allowed only its own "
                 "topics, data encrypted (tecs security init DIR; docs/dds.md, Security)")
      ->check(CLI::ExistingDirectory);
  cmd.add_option("--hosts", opt.hosts,
                 "Run each node on its own host: the file names hosts, their addresses and nodes; here they are network "
                 "namespaces made for the run and deleted after it (needs root; docs/dds.md, Network)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--domain", opt.domain, "DDS domain id of the run (default: one of its own, 1-230)")->check(nodes::domain_id_check());
  cmd.add_option("--partition", opt.partition, "DDS partition of the run (default: one of its own, tecs-PID-N)");
}

// The controllers, their timeouts, handovers and the launcher's supervision.
void add_control_options(CLI::App& cmd, launch::LaunchOptions& opt) {
  cmd.add_option("--controller", opt.controller, "Reel controller implementation for the reel-controller node");
  cmd.add_option("--peer-timeout", opt.peer_timeout_s, "Seconds a peer silent during the run is waited for before it is lost")
      ->check(nodes::positive_number());
  cmd.add_option("--match-timeout", opt.match_timeout_s,
                 "Seconds every node waits for its peers to match at start-up (a node left out by --without: yours)")
      ->check(nodes::positive_number());
  cmd.add_option("--standby", opt.standby,
                 "Back a node with a hot standby (reel-controller): a second one that computes every tick, applied only if "
                 "the first is lost (its command line carries --standby)");
  cmd.add_option("--swap", opt.swaps,
                 "TICK:CONTROLLER: from that tick apply another reel controller: an implementation (started as source "
                 "reel-controller-CONTROLLER, activated on that tick's frame) or a source already in the run; repeatable. "
                 "tecs run --swap is its in-process twin; tecs swap does it to a running stack");
  cmd.add_option("--respawn", opt.respawn,
                 "NODE or NODE=N: restart the node (reel-controller, crawler) when it dies, at most N times (default 3); "
                 "repeatable");
  cmd.add_option("--handover-timeout", opt.handover_timeout_s,
                 "Lockstep: seconds a controller handed over to may take to answer before the previous one goes on")
      ->check(nodes::positive_number());
  cmd.add_option("--failover-ticks", opt.failover_ticks,
                 "Real time: ticks the active controller may miss in a row before its standby takes over")
      ->check(nodes::positive_number());
  cmd.add_flag("--detach", opt.detach,
               "Let the nodes run on if this launcher dies (by default a node stops at a tick boundary, every file valid, "
               "when its launcher is gone, even killed by SIGKILL)");
}

// What is recorded, and the live view.
void add_record_options(CLI::App& cmd, launch::LaunchOptions& opt) {
  cmd.add_flag("--no-record", opt.no_record, "Do not record the run (default: every topic to OUT/recording.mcap)");
  cmd.add_flag("--record-instances", opt.record_instances,
               "Record the per-instance telemetry topics too (SegmentTelemetry, AccelSample, NavSample: what "
               "tecs/SensorFrame carries, one sample per segment or body; about twice the recorder's cost)");
  cmd.add_option_function<std::string>(
         "--recorder",
         [&opt](const std::string& who) { opt.recorder = who == "process" ? launch::RecorderKind::process : launch::RecorderKind::plant; },
         "Who records: plant (in the plant process, off its hot path; default) or process (a tecs-recorder node, "
         "always so when the plant is left out)")
      ->check(CLI::IsMember({"plant", "process"}));
  cmd.add_option("--live", opt.live_port,
                 "PORT: serve the run live to Foxglove Studio on ws://localhost:PORT (a tecs bridge node; Foxglove's default "
                 "port is 8765)")
      ->check(CLI::Range(1, 65535));
  cmd.add_option("--record-topics", opt.record_topics, "Topics to record (default: every topic but the per-instance telemetry)");
  cmd.add_option("--record-every", opt.record_every,
                 "Of the per-tick topics (telemetry, commands, guidance) record every Nth tick only (long runs)")
      ->check(nodes::positive_number());
}

// Where and at what priority the nodes run.
void add_placement_options(CLI::App& cmd, launch::LaunchOptions& opt) {
  cmd.add_flag("--pin", opt.pin,
               "Pin the nodes to CPUs: the plant and the recording thread on the last CPU; the reel controller and the "
               "crawler (under SCHED_BATCH, yielding to the controller) on the one before (the fastest lockstep layout on "
               "two CPUs)");
  cmd.add_option("--cpu", opt.cpu, "NODE=CPUS: run a node on these CPUs (e.g. plant=1, recorder=0,1); repeatable, over --pin");
  cmd.add_option("--rt-priority", opt.rt_priority,
                 "Real time: run the plant, reel controller and crawler (every thread) under SCHED_FIFO at this priority, "
                 "1-99 (needs CAP_SYS_NICE); the recorder stays at the default")
      ->check(CLI::Range(exec::kMinRtPriority, exec::kMaxRtPriority));
  cmd.add_flag("--idle-poll", opt.idle_poll,
               "Real time: keep every CPU busy at idle priority (SCHED_IDLE spinners) while the run lasts, so that a "
               "vCPU never halts between ticks; costs every CPU");
}

}  // namespace

CommandRunner add_launch_command(CLI::App& app) {
  auto opt = std::make_shared<launch::LaunchOptions>();
  auto* cmd = app.add_subcommand("launch",
                                 "Run a scenario through the multi-process DDS stack (plant, reel controller, crawler\n"
                                 "planner) on a private domain, loopback only unless --dds-config says otherwise.\n"
                                 "Example: tecs launch scenarios/crawl_1km_to_5km.yaml --out out/crawl\n"
                                 "         tecs launch scenarios/station_keeping.yaml --without reel-controller");
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "Output folder (default out/<scenario name>)");
  cmd->add_option("--without", opt->without, "Leave a node out (plant, reel-controller, crawler); repeatable");
  nodes::add_time_mode_option(*cmd, opt->mode, "lockstep (deterministic) or realtime (paced at the control rate)");
  add_network_options(*cmd, *opt);
  add_control_options(*cmd, *opt);
  add_record_options(*cmd, *opt);
  add_placement_options(*cmd, *opt);
  return [opt] {
    opt->known_controllers = controllers::reel_controller_names();  // refused before anything starts
    return launch::run_launch(*opt);
  };
}

}  // namespace tecs::apps
