#include "tecs/launch/launch_run.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "tecs/core/node_names.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/dds/network_config.hpp"
#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/launch/idle_pollers.hpp"
#include "tecs/launch/launch_plan.hpp"
#include "tecs/launch/launch_record.hpp"
#include "tecs/launch/run_reports.hpp"
#include "tecs/launch/supervisor.hpp"

namespace tecs::launch {

namespace {

namespace fs = std::filesystem;

// A former run's files in the output folder are never taken for this one's.
void prepare_output(const fs::path& out) {
  fs::create_directories(out);
  std::error_code no_matter;
  fs::remove(out / "rate_group.json", no_matter);
  fs::remove(out / "recording.mcap", no_matter);
  fs::remove(out / "recording.json", no_matter);
  fs::remove(out / "timeseries.csv", no_matter);  // a cut counts from this run's first row, not an old one
  fs::remove(out / "summary.json", no_matter);    // a plant that fails early leaves none, not an old run's
  for (const char* dir : {"analysis", "csv"}) fs::remove_all(out / dir, no_matter);  // an old run's analysis and export
  for (const char* dir : {"rate_groups", "state", "logs"}) {                         // the planner's state: never resumed by a new run
    fs::remove_all(out / dir, no_matter);
    fs::create_directories(out / dir);
  }
}

//! Whether a CSV file holds a row after its header (a run's first tick is written).
bool csv_has_a_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  return std::getline(in, line) && std::getline(in, line) && !line.empty();
}

void write_host_configs(const LaunchPlan& plan) {
  dds::HostNetwork network{kHostInterface, {}};
  for (const auto& h : plan.hosts->hosts) network.peers.push_back(h.address);
  fs::create_directories(plan.out / "dds");
  for (const auto& h : plan.hosts->hosts) std::ofstream(plan.out / "dds" / (h.name + ".xml")) << dds::host_config_xml(network);
}

// --hosts: the namespaces, made for the run; the cuts count from the run's first tick (the
// plant's first row of timeseries.csv, each row flushed as written), when the plant is ours.
void make_hosts(const LaunchPlan& plan, LaunchRecord& record, std::optional<NetworkHosts>& hosts) {
  if (!plan.hosts) return;
  write_host_configs(plan);
  const fs::path first_rows = plan.out / "timeseries.csv";
  std::function<bool()> started;
  if (!plan.left_out(std::string(core::names::kPlant))) started = [first_rows] { return csv_has_a_row(first_rows); };
  hosts.emplace(*plan.hosts, plan.host_tag, started);
  for (const auto& h : plan.hosts->hosts) {
    record.json()["hosts"][h.name] = {{"address", h.address}, {"nodes", h.nodes}, {"netns", NetworkHosts::netns(plan.host_tag, h.name)}};
  }
}

void count_dropped(const LaunchPlan& plan, const NetworkHosts& hosts, LaunchRecord& record) {
  for (const auto& h : plan.hosts->hosts) {
    const std::uint64_t dropped = hosts.dropped(h.name);
    record.json()["hosts"][h.name]["dropped_datagrams"] = dropped;
    if (dropped > 0) exec::log::info("host {}: {} datagrams dropped on its link", h.name, dropped);
  }
}

// The files of the run that exist in its folder, as the result line lists them.
std::string written_files(const fs::path& out) {
  std::string files;
  for (const char* f : {"timeseries.csv", "summary.json", "rate_group.json", "launch.json", "logs/", "recording.mcap", "recording.json"}) {
    if (fs::exists(out / f)) files += std::string(files.empty() ? "" : ", ") + f;
  }
  return files.empty() ? "nothing" : files;
}

std::string verdict(int exit_status, const fs::path& out, const LaunchRecord& record) {
  switch (core::node_exit_status(exit_status)) {
    case core::ExitStatus::success:
      return "completed";
    case core::ExitStatus::stopped:
      return "stopped by a signal";
    case core::ExitStatus::lost_data:
      return "ran, but lost data: " + (record.failure() ? *record.failure() : lost_data_reason(out));
    default:
      return "ended with errors";
  }
}

void say_result(const LaunchPlan& plan, int exit_status, double wall_s, const LaunchRecord& record) {
  exec::say("tecs launch: {}: {} in {:.1f} s wall; wrote {} ({})", plan.scenario.name, verdict(exit_status, plan.out, record), wall_s,
            plan.out.string(), written_files(plan.out));
}

}  // namespace

int run_launch(const LaunchOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const LaunchPlan plan = plan_launch(opt, LaunchContext::of_this_process());
  prepare_output(plan.out);
  const exec::StopOnSignal stop_on_signal;
  LaunchRecord record(plan, opt);
  std::optional<NetworkHosts> hosts;  // deleted after the run, whatever its end
  make_hosts(plan, record, hosts);
  std::optional<IdlePollers> pollers;
  if (opt.idle_poll) {
    const std::vector<int> poll_cpus = exec::available_cpus();
    pollers.emplace(poll_cpus);
    record.json()["idle_poll_cpus"] = poll_cpus;
  }
  exec::say("tecs launch: {} on DDS domain {}, partition {} ({}{}); node logs in {}", plan.scenario.name, plan.domain, plan.partition,
            dds::to_string(opt.mode), opt.keystore.empty() ? "" : ", DDS Security with keystore " + opt.keystore,
            (plan.out / "logs").string());
  PosixProcesses processes(!opt.detach);
  Supervisor supervisor(plan, processes, record);
  int exit_status = supervisor.run([] { return exec::stop_requested() ? exec::stop_signal() : 0; });
  if (hosts) count_dropped(plan, *hosts, record);
  if (plan.records() && exit_status == 0 && recording_lost(plan.out)) exit_status = core::exit_code(core::ExitStatus::lost_data);
  if (!gather_rate_groups(plan.out) && exit_status == 0) exit_status = core::exit_code(core::ExitStatus::lost_data);
  record.json()["handovers"] = handovers_of(plan.out / "rate_group.json");
  record.save();
  if (record.failure() && exit_status == 0) exit_status = core::exit_code(core::ExitStatus::lost_data);
  if (opt.mode == dds::TimeMode::realtime && !plan.left_out(std::string(core::names::kPlant))) {
    report_real_time(plan.out / "rate_group.json", opt.idle_poll);
  }
  say_result(plan, exit_status, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(), record);
  return exit_status;
}

}  // namespace tecs::launch
