// `tecs run`: the whole system in one process — plant, reel controller and crawler planner,
// tick by tick (tecs::loop::ClosedLoop, on the one tick engine) — writing the same output
// folder as `tecs sim`, with its handovers in summary.json as `tecs launch` writes them.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "run_driver.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/node_names.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/launch/swap_spec.hpp"
#include "tecs/loop/closed_loop.hpp"

namespace tecs::apps {

namespace {
struct RunOptions {
  std::string scenario;
  std::string out;
  std::string controller;
  std::vector<std::string> swaps;  // TICK:CONTROLLER
  bool quiet = false;
};

// --swap TICK:X, the in-process twin of `tecs swap` and `tecs launch --swap`.
void add_swaps(loop::ClosedLoop& loop, const std::vector<std::string>& asked) {
  for (const launch::Swap& s : launch::parse_swaps(asked, {std::string(core::names::kReelController)})) {
    if (!s.implementation.empty()) loop.add_controller(s.source, s.implementation, s.tick);
    loop.hand_over(s.tick, s.source);
  }
}

int run_closed_loop(const RunOptions& opt) {
  const core::Scenario scenario = core::load_scenario(opt.scenario);
  engine::FolderSink sink(opt.out, scenario);
  loop::ClosedLoop loop(scenario, opt.controller.empty() ? std::nullopt : std::optional<std::string>(opt.controller), &sink);
  add_swaps(loop, opt.swaps);
  return core::exit_code(drive_run({"run", opt.quiet}, loop.engine(), sink, [&] { loop.step(); }));
}
}  // namespace

CommandRunner add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  std::string names;
  for (const auto& n : controllers::reel_controller_names()) names += (names.empty() ? "" : ", ") + n;
  auto* cmd = app.add_subcommand("run",
                                 "Run a scenario closed loop in one process (plant, reel controller, crawler planner)\n"
                                 "and write its output folder.\n"
                                 "Example: tecs run scenarios/crawl_1km_to_5km.yaml --out out/crawl");
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "Output folder (created)")->required();
  cmd->add_option("--controller", opt->controller, "Reel controller (default: the scenario's control.reel_controller): " + names);
  cmd->add_option("--swap", opt->swaps,
                  "TICK:CONTROLLER: from that tick apply another reel controller, an implementation activated on the tick's "
                  "frame (source reel-controller-CONTROLLER), or a source already in the loop (reel-controller: the first); "
                  "repeatable. The in-process twin of tecs swap");
  cmd->add_flag("--quiet", opt->quiet, "No progress line");
  return [opt] { return run_closed_loop(*opt); };
}

}  // namespace tecs::apps
