// `tecs sim`: integrates the plant of a scenario with no controller (actuators hold still)
// and writes its output folder. With dopri45 the integrator steps across the control ticks
// (nothing waits for them): outputs by dense output, terminator crossings located inside the
// steps, the density evaluated at every stage (Plant::run_free_to); --every-tick stops at
// every tick instead, as under control.
#include <algorithm>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "run_driver.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/engine/tick_engine.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::apps {

namespace {
struct SimOptions {
  std::string scenario;
  std::string out;
  bool quiet = false;
  bool every_tick = false;
};

bool steps_across_ticks(const core::Scenario& sc, const SimOptions& opt) {
  return !opt.every_tick && sc.simulation.integrator.method == core::IntegratorSettings::Method::dopri45;
}

int run_sim(const SimOptions& opt) {
  core::Scenario scenario = core::load_scenario(opt.scenario);
  const bool free_stepping = steps_across_ticks(scenario, opt);
  if (free_stepping) {
    scenario.environment.density_update = core::Environment::DensityUpdate::evaluation;
    spdlog::info(
        "tecs sim: t = 0 s: dopri45 steps across the control ticks (outputs by dense output, the density at "
        "every stage; --every-tick to stop at each tick)");
  }
  plant::Plant plant(scenario);
  engine::FolderSink sink(opt.out, scenario);
  engine::TickEngine engine(plant, &sink);
  const std::int64_t per_output = plant.timing().ticks_per_output, ticks = plant.timing().ticks;
  auto tick = [&] {
    if (free_stepping) {
      engine.coast_to(std::min(ticks, (plant.tick() / per_output + 1) * per_output));
    } else {
      engine.advance_uncommanded();
    }
  };
  return core::exit_code(drive_run({"sim", opt.quiet}, engine, sink, tick));
}
}  // namespace

CommandRunner add_sim_command(CLI::App& app) {
  auto opt = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand("sim",
                                 "Run a scenario's plant alone (no controller) and write its output folder.\n"
                                 "Example: tecs sim scenarios/station_keeping.yaml --out out/station_keeping");
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "Output folder (created)")->required();
  cmd->add_flag("--quiet", opt->quiet, "No progress line");
  cmd->add_flag("--every-tick", opt->every_tick,
                "dopri45: stop at every control tick (as under control) instead of "
                "stepping across them");
  return [opt] { return run_sim(*opt); };
}

}  // namespace tecs::apps
