#include "node_options.hpp"

#include "cpu_affinity.hpp"
#include "real_time_priority.hpp"

#include <ctime>

namespace tecs::nodes {

void add_node_options(CLI::App& app, NodeOptions& o) {
  app.add_option("scenario", o.scenario_path, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--domain", o.domain, "DDS domain id of the run (1-230)")->required()->check(CLI::Range(0, 232));
  app.add_option("--partition", o.partition, "DDS partition of the run")->required();
  app.add_option("--dds-config", o.dds_config, "Cyclone DDS configuration file (default: built-in, loopback only)")
      ->check(CLI::ExistingFile);
  app.add_option("--peer-timeout", o.peer_timeout_s, "Seconds a silent peer is waited for before it is lost")
      ->check(CLI::PositiveNumber);
  app.add_option("--match-timeout", o.match_timeout_s, "Seconds to wait for peers at start-up")->check(CLI::PositiveNumber);
  add_cpus_option(app, o.cpus);
  app.add_option("--rt-priority", o.rt_priority,
                 "Run this node (every thread, DDS's too) under SCHED_FIFO at this priority, 1-99 (needs CAP_SYS_NICE)")
      ->check(CLI::Range(kMinRtPriority, kMaxRtPriority));
  // Replaces add_cpus_option's callback with one that applies both, before DDS starts.
  app.callback([&o] {
    try {
      run_on_cpus(o.cpus);
      run_at_rt_priority(o.rt_priority);
    } catch (const std::runtime_error& e) {
      throw CLI::ValidationError(std::string(e.what()));
    }
  });
}

void add_cpus_option(CLI::App& app, std::vector<int>& cpus) {
  app.add_option("--cpus", cpus, "Run this node (every thread, DDS's too) on these CPUs only, e.g. 1 or 0,1")
      ->delimiter(',')
      ->check(CLI::Range(0, 1023));
  // Applied at once, before the node creates its DDS participant (and its threads).
  app.callback([&cpus] {
    try {
      run_on_cpus(cpus);
    } catch (const std::runtime_error& e) {
      throw CLI::ValidationError(std::string(e.what()));
    }
  });
}

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

}  // namespace tecs::nodes
