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
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/node_names.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/dds/authority_codec.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/launch/spawn.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/peer_wait.hpp"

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
  argv.insert(argv.end(),
              {"--domain", std::to_string(opt.dds.domain), "--partition", opt.dds.partition, "--controller", opt.to, "--source", source});
  if (opt.at_tick >= 0) argv.insert(argv.end(), {"--from-tick", std::to_string(opt.at_tick)});
  if (opt.dds.config) argv.insert(argv.end(), {"--dds-config", *opt.dds.config});
  if (opt.dds.keystore) argv.insert(argv.end(), {"--secure", fs::absolute(*opt.dds.keystore).string()});  // its identity: reel-controller
  const pid_t pid = launch::spawn(argv, {.new_session = true, .output_file = opt.log, .environment = {}});
  exec::say("tecs swap: started {} (pid {}): {}", source, pid, launch::command_line(argv));
  return pid;
}

// The plant's word: its tecs/ControlAuthority naming the source from the request on (or going
// back from it); none by the deadline.
struct PlantAnswer {
  std::optional<std::int64_t> applied_from;
  std::optional<std::string> went_back_to;
};
// The request is sent again every 0.5 s until the plant answers: requests are volatile, and a
// reader of them matched first (a recorder's, a bridge's) may not be the plant's. The plant takes
// a request id once.
PlantAnswer await_answer(const dds::ControlAuthorityReader& authority, const std::string& source, std::int64_t request_id, double timeout_s,
                         const std::function<void()>& send) {
  PlantAnswer a;
  const auto now = [] { return std::chrono::steady_clock::now(); };
  const auto deadline = now() + std::chrono::duration<double>(timeout_s);
  auto next_send = now();
  while (!a.applied_from && !a.went_back_to && now() < deadline) {
    if (now() >= next_send) {
      send();
      next_send = now() + std::chrono::milliseconds(500);
    }
    authority.take([&](const dds::AuthorityChange& c) {
      if (c.request_id == request_id && c.active == source)
        a.applied_from = c.tick;
      else if (!a.applied_from && c.previous == source && c.reason == core::HandoverReason::reverted)
        a.went_back_to = c.active;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return a;
}

// The plant's latest tecs/ControlAuthority: transient-local, so a reader that has just matched
// gets it within moments; none within 1 s: unknown.
std::optional<dds::AuthorityChange> current_authority(const dds::ControlAuthorityReader& authority) {
  std::optional<dds::AuthorityChange> last;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (!last && std::chrono::steady_clock::now() < deadline) {
    authority.take([&](const dds::AuthorityChange& c) { last = c; });
    if (!last) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  authority.take([&](const dds::AuthorityChange& c) { last = c; });  // a change that came with it
  return last;
}

int run_swap(const SwapOptions& opt) {
  if (opt.to.empty() == opt.to_source.empty()) throw std::invalid_argument("give one of --to NAME and --to-source NAME");
  if (!opt.to.empty()) controllers::make_reel_controller(opt.to);  // an unknown name refused before anything starts
  const std::string source =
      !opt.to_source.empty() ? opt.to_source : (!opt.source.empty() ? opt.source : core::names::swapped_in_source(opt.to));
  dds::Domain domain = nodes::join_run(opt.dds);
  dds::ControlAuthorityReader authority(domain);
  dds::HandoverRequestWriter requests(domain);
  if (!opt.to.empty()) start_controller(opt, source);
  const auto started = std::chrono::steady_clock::now();
  // The plant: the one writer of tecs/ControlAuthority (a recorder also reads requests, and a
  // request written when only its reader is there never reaches the plant: they are volatile).
  const auto plant_missing = [&] {
    return authority.matched_writers() == 0 || requests.matched_readers() == 0 ? std::string(" the plant") : std::string();
  };
  exec::say("tecs swap: waiting up to {} s (--timeout) for the plant on DDS domain {}, partition {}", opt.timeout_s, opt.dds.domain,
            opt.dds.partition);
  if (nodes::wait_for_peers(plant_missing, opt.timeout_s) != nodes::PeerWait::matched) {
    exec::say("tecs swap: no plant on DDS domain {}, partition {} within {} s: nothing swapped", opt.dds.domain, opt.dds.partition,
              opt.timeout_s);
    return core::exit_code(core::ExitStatus::bad_input);
  }
  if (!opt.to_source.empty() && opt.at_tick < 0) {  // (for a later tick the plant answers: see below)
    if (const auto now = current_authority(authority); now && now->active == source) {
      exec::say("tecs swap: already applied: the plant applies {} since tick {} ({}): nothing to swap", source, now->tick,
                core::to_string(now->reason));
      return core::exit_code(core::ExitStatus::success);
    }
  }
  const std::int64_t request_id = static_cast<std::int64_t>(getpid()) * 1000 + 1;
  exec::say("tecs swap: asking the plant to apply {}{}", source,
            opt.at_tick >= 0 ? " from tick " + std::to_string(opt.at_tick) : std::string(" at once"));
  const double left_s = opt.timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const PlantAnswer answer = await_answer(authority, source, request_id, left_s, [&] {
    requests.write({request_id, source, opt.at_tick});
  });
  if (answer.applied_from) {
    exec::say("tecs swap: applied: the plant applies {} from tick {}", source, *answer.applied_from);
    return core::exit_code(core::ExitStatus::success);
  }
  exec::say("tecs swap: NOT applied: {}", answer.went_back_to
                                              ? "the plant went back to " + *answer.went_back_to + ": " + source + " did not answer"
                                              : "the plant did not apply " + source + " within " + fmt::format("{}", opt.timeout_s) + " s");
  return core::exit_code(core::ExitStatus::failed);
}

}  // namespace

CommandRunner add_swap_command(CLI::App& app) {
  auto opt = std::make_shared<SwapOptions>();
  auto* cmd = app.add_subcommand(
      "swap",
      "Hand a running stack's actuators to another reel controller while the loop runs: ours by name (started\n"
      "here, activated on the frame of --at-tick), or one already answering (--to-source). The plant switches\n"
      "at the tick boundary; the handover is in launch.json and summary.json (handovers).\n"
      "Exit status: 0 applied; 1 not applied (the plant went back, or timed out); 2 bad input, or no plant within --timeout.\n"
      "Example: tecs swap --domain 17 --partition tecs-123-456 --to passive --at-tick 20000");
  nodes::add_dds_options(*cmd, opt->dds, "operator", "of the run (launch.json)");
  cmd->add_option("--to", opt->to, "Start our reel controller of this implementation (paper, passive, none) and apply it");
  cmd->add_option("--source", opt->source, "Its source name (default reel-controller-NAME)");
  cmd->add_option("--to-source", opt->to_source, "Apply a controller already answering, by its source name");
  cmd->add_option("--at-tick", opt->at_tick, "The first tick to apply it on (default: the next tick the plant runs)")
      ->check(nodes::non_negative_number());
  cmd->add_option("--scenario", opt->scenario, "Scenario file for the started controller (default: the run's tecs/Scenario)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--log", opt->log, "Write the started controller's output to this file (default: this terminal)");
  cmd->add_option("--timeout", opt->timeout_s, "Seconds to wait for the plant's answer")->check(nodes::positive_number());
  return [opt] { return run_swap(*opt); };
}

}  // namespace tecs::apps
