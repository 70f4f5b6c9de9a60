// `tecs swap`: hands a running stack's actuators to another reel controller, hardware-in-the-
// loop style, while the loop runs (docs/dds.md, "Swapping controllers while the loop runs").
//   --to NAME: starts our tecs-reel-controller NAME as source reel-controller-NAME (or --source)
//       on the run's domain and partition, activated on the frame of --at-tick (it gets the tick
//       from the sensors' history if it joins late), and asks the plant to apply it from that tick;
//   --to-source NAME: asks the plant to apply a controller already answering (one started by
//       hand, a foreign one, or back to the one before).
// The request goes on tecs/HandoverRequest; the plant, which owns the choice, switches at the
// tick boundary and says so on tecs/ControlAuthority, which swap waits for and prints.
// Exit status: 0 the plant applies the new source; 1 it did not within --timeout (or went back).
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>
#include <system_error>

#include "commands.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/exec/log.hpp"

extern char** environ;

namespace tecs::apps {

namespace {

namespace fs = std::filesystem;

struct SwapOptions {
  nodes::DdsRun dds;
  std::string to;         // an implementation to start
  std::string source;     // its source name (default reel-controller-TO)
  std::string to_source;  // or an existing source
  std::int64_t at_tick = -1;
  std::string scenario;  // for the started controller (default: the run's tecs/Scenario)
  std::string log;       // its output (default: this process's)
  double timeout_s = 30.0;
};

// Starts our controller as its own session (it outlives this command, and stops at the run's
// end); returns its pid.
pid_t start_controller(const SwapOptions& opt, const std::string& source) {
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path() / "tecs-reel-controller";
  std::vector<std::string> argv = {bin.string()};
  if (!opt.scenario.empty()) argv.push_back(opt.scenario);
  for (const std::string& a : {std::string("--domain"), std::to_string(opt.dds.domain), std::string("--partition"), opt.dds.partition,
                               std::string("--controller"), opt.to, std::string("--source"), source}) {
    argv.push_back(a);
  }
  if (opt.at_tick >= 0) argv.insert(argv.end(), {"--from-tick", std::to_string(opt.at_tick)});
  if (opt.dds.config) argv.insert(argv.end(), {"--dds-config", *opt.dds.config});
  if (opt.dds.keystore) argv.insert(argv.end(), {"--secure", fs::absolute(*opt.dds.keystore).string()});  // its identity: reel-controller
  std::vector<char*> args;
  args.reserve(argv.size());
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (!opt.log.empty()) {
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, opt.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &files, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::generic_category().message(rc));
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + a;
  exec::log::info("started {} (pid {}): {}", source, pid, line);
  return pid;
}

int run_swap(const SwapOptions& opt) {
  if (opt.to.empty() == opt.to_source.empty()) throw std::invalid_argument("give one of --to NAME and --to-source NAME");
  const std::string source = !opt.to_source.empty() ? opt.to_source : (!opt.source.empty() ? opt.source : "reel-controller-" + opt.to);
  dds::Domain domain = nodes::join_run(opt.dds);
  dds::Reader<tecs_msg_ControlAuthority> authority(domain);
  dds::Writer<tecs_msg_HandoverRequest> requests(domain);
  if (!opt.to.empty()) start_controller(opt, source);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(opt.timeout_s);
  while (requests.matched_readers() == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      exec::log::error("no plant on domain {}, partition {} within {} s", opt.dds.domain, opt.dds.partition, opt.timeout_s);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::int64_t request_id = static_cast<std::int64_t>(getpid()) * 1000 + 1;
  requests.write({.stamp = {.tick = opt.at_tick, .time_ns = 0},
                  .request_id = request_id,
                  .to_source = const_cast<char*>(source.c_str()),
                  .at_tick = opt.at_tick});
  requests.flush();
  requests.wait_for_acks(5.0);
  exec::log::info("asked the plant to apply {}{}", source,
                  opt.at_tick >= 0 ? " from tick " + std::to_string(opt.at_tick) : std::string(" at once"));
  // The plant's word: its tecs/ControlAuthority naming the source (or going back from it).
  std::optional<std::int64_t> applied_from;
  std::optional<std::string> went_back;
  while (!applied_from && !went_back && std::chrono::steady_clock::now() < deadline) {
    authority.take([&](const tecs_msg_ControlAuthority& a) {
      const std::string active = a.active_source ? a.active_source : "";
      const std::string previous = a.previous_source ? a.previous_source : "";
      if (a.request_id == request_id && active == source)
        applied_from = a.stamp.tick;
      else if (!applied_from && previous == source && a.reason == tecs_msg_HANDOVER_REVERTED)
        went_back = active;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (applied_from) {
    exec::log::info("the plant applies {} from tick {}", source, *applied_from);
    return 0;
  }
  exec::log::error("{}", went_back ? "the plant went back to " + *went_back + ": " + source + " did not answer"
                                   : "the plant did not apply " + source + " within " + std::to_string(opt.timeout_s) + " s");
  return 1;
}

}  // namespace

CommandRunner add_swap_command(CLI::App& app) {
  auto opt = std::make_shared<SwapOptions>();
  auto* cmd = app.add_subcommand("swap",
                                 "Hand a running stack's actuators to another reel controller while the loop runs: ours by name (started\n"
                                 "here, activated on the frame of --at-tick), or one already answering (--to-source). The plant switches\n"
                                 "at the tick boundary; the handover is in launch.json and summary.json (handovers).\n"
                                 "Exit status: 0 applied; 1 not applied (the plant went back, or timed out).\n"
                                 "Example: tecs swap --domain 17 --partition tecs-123-456 --to passive --at-tick 20000");
  nodes::add_dds_options(*cmd, opt->dds, "operator", "of the run (launch.json)");
  cmd->add_option("--to", opt->to, "Start our reel controller of this implementation (paper, passive, none) and apply it");
  cmd->add_option("--source", opt->source, "Its source name (default reel-controller-NAME)");
  cmd->add_option("--to-source", opt->to_source, "Apply a controller already answering, by its source name");
  cmd->add_option("--at-tick", opt->at_tick, "The first tick to apply it on (default: the next tick the plant runs)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--scenario", opt->scenario, "Scenario file for the started controller (default: the run's tecs/Scenario)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--log", opt->log, "Write the started controller's output to this file (default: this terminal)");
  cmd->add_option("--timeout", opt->timeout_s, "Seconds to wait for the plant's answer")->check(CLI::PositiveNumber);
  return [opt] {
    try {
      return run_swap(*opt);
    } catch (const std::invalid_argument& e) {
      exec::log::error("{}", e.what());
      return 2;
    }
  };
}

}  // namespace tecs::apps
