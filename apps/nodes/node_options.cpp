#include "node_options.hpp"

#include "cpu_affinity.hpp"
#include "real_time_priority.hpp"

#include <ctime>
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

void add_node_options(CLI::App& app, NodeOptions& o) {
  app.add_option("scenario", o.scenario_path, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--domain", o.domain, "DDS domain id of the run (1-230)")->required()->check(CLI::Range(0, 232));
  app.add_option("--partition", o.partition, "DDS partition of the run")->required();
  app.add_option("--dds-config", o.dds_config, "Cyclone DDS configuration file (default: built-in, loopback only)")
      ->check(CLI::ExistingFile);
  app.add_option("--peer-timeout", o.peer_timeout_s, "Seconds a silent peer is waited for before it is lost")
      ->check(CLI::PositiveNumber);
  app.add_option("--match-timeout", o.match_timeout_s, "Seconds to wait for peers at start-up")->check(CLI::PositiveNumber);
  add_cpus_flag(app, o.cpus);
  app.add_option("--rt-priority", o.rt_priority,
                 "Run this node (every thread, DDS's too) under SCHED_FIFO at this priority, 1-99 (needs CAP_SYS_NICE)")
      ->check(CLI::Range(kMinRtPriority, kMaxRtPriority));
  apply_when_parsed(app, [&o] {
    run_on_cpus(o.cpus);
    run_at_rt_priority(o.rt_priority);
  });
}

void add_cpus_option(CLI::App& app, std::vector<int>& cpus) {
  add_cpus_flag(app, cpus);
  apply_when_parsed(app, [&cpus] { run_on_cpus(cpus); });
}

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

}  // namespace tecs::nodes
