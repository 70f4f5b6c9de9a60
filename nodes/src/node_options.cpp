#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/cli_checks.hpp"

#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/launcher_watch.hpp"
#include "tecs/exec/real_time_priority.hpp"
#include "tecs/security/credentials.hpp"
#include "tecs/security/openssl.hpp"

#include <functional>
#include <utility>

namespace tecs::nodes {

namespace {

void add_cpus_flag(CLI::App& app, std::vector<int>& cpus) {
  app.add_option("--cpus", cpus, "Run this node (every thread, DDS's too) on these CPUs only, e.g. 1 or 0,1")
      ->delimiter(',')
      ->check(CLI::Range(0, 1023));
}

// The app's one callback: `apply` runs as soon as the command line is parsed, before the node
// creates its DDS participant (and its threads, which then inherit what it set); what it
// throws is reported as a command-line error.
void apply_when_parsed(CLI::App& app, std::function<void()> apply) {
  app.callback([apply = std::move(apply)] {
    try {
      apply();
    } catch (const std::runtime_error& e) {
      throw CLI::ValidationError(std::string(e.what()));
    }
  });
}

}  // namespace

void add_node_options(CLI::App& app, NodeOptions& o, const std::string& identity, bool scenario_required) {
  auto* scenario = app.add_option(
      "scenario", o.scenario_path,
      scenario_required ? "Scenario YAML file" : "Scenario YAML file (default: the run's tecs/Scenario, as the plant publishes it)");
  scenario->check(CLI::ExistingFile);
  if (scenario_required) scenario->required();
  add_dds_options(app, o.dds, identity);
  app.add_option("--peer-timeout", o.peer_timeout_s, "Seconds a silent peer is waited for before it is lost")->check(positive_number());
  app.add_option("--match-timeout", o.match_timeout_s, "Seconds to wait for peers at start-up")->check(positive_number());
  app.add_option("--health-report", o.health_report, "Write the rate group's health to this JSON file when the node stops");
  add_cpus_flag(app, o.cpus);
  app.add_option("--rt-priority", o.rt_priority,
                 "Run this node (every thread, DDS's too) under SCHED_FIFO at this priority, 1-99 (needs CAP_SYS_NICE)")
      ->check(CLI::Range(exec::kMinRtPriority, exec::kMaxRtPriority));
  app.add_flag("--sched-batch", o.sched_batch,
               "Run this node (every thread, DDS's too) under SCHED_BATCH: a fair share, but it never preempts a waking task, "
               "so a node on the same CPU answers first (tecs launch --pin: the crawler planner); --rt-priority overrides it");
  add_log_options(app, o.log);
  apply_when_parsed(app, [&o] {
    exec::stop_when_launcher_dies();
    exec::run_on_cpus(o.cpus);
    exec::run_in_background(o.sched_batch);
    exec::run_at_rt_priority(o.rt_priority);
  });
}

void add_dds_options(CLI::App& app, DdsRun& run, const std::string& identity, const std::string& whose, bool required) {
  run.identity = identity;
  auto* domain = app.add_option("--domain", run.domain, "DDS domain id " + whose)->check(domain_id_check());
  auto* partition = app.add_option("--partition", run.partition, "DDS partition " + whose);
  if (required) {
    domain->required();
    partition->required();
  }
  app.add_option("--dds-config", run.config, "Cyclone DDS configuration file (default: built-in, loopback only)")->check(CLI::ExistingFile);
  app.add_option("--secure", run.keystore, "Run with DDS Security: this keystore's identity (tecs security init DIR)");
  app.add_option("--identity", run.identity, "The keystore's node to be, with --secure")->capture_default_str();
}

dds::Domain join_run(const DdsRun& run) {
  std::optional<dds::ParticipantSecurity> security;
  if (run.keystore) {
    if (run.identity.empty()) throw security::SecurityError("--secure " + *run.keystore + " needs --identity NAME");
    security = security::node_credentials(*run.keystore, run.identity);
  }
  return dds::Domain(run.domain, dds::load_config(run.config), run.partition, std::move(security));
}

void add_log_options(CLI::App& app, exec::log::Options& o) {
  app.add_option("--log-level", o.level,
                 "Log level: trace, debug, info, warn, error, critical, off (default: SPDLOG_LEVEL, else info on a terminal, "
                 "warn otherwise)")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_option("--log-file", o.file, "Also write the log to this file, at least at info (tecs launch: OUT/logs/NODE.log)");
}

CLI::Option* add_time_mode_option(CLI::App& app, dds::TimeMode& mode, const std::string& what) {
  return app
      .add_option_function<std::string>(
          "--mode",
          [&mode](const std::string& s) {
            mode = s == dds::to_string(dds::TimeMode::realtime) ? dds::TimeMode::realtime : dds::TimeMode::lockstep;
          },
          what)
      ->check(CLI::IsMember({std::string(dds::to_string(dds::TimeMode::lockstep)), std::string(dds::to_string(dds::TimeMode::realtime))}));
}

void add_cpus_option(CLI::App& app, std::vector<int>& cpus) {
  add_cpus_flag(app, cpus);
  apply_when_parsed(app, [&cpus] {
    exec::stop_when_launcher_dies();
    exec::run_on_cpus(cpus);
  });
}

}  // namespace tecs::nodes
