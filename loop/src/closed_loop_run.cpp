#include "tecs/loop/closed_loop_run.hpp"

#include <chrono>

#include "tecs/loop/closed_loop.hpp"
#include "tecs/plant/run_output.hpp"

namespace tecs::loop {

double run_closed_loop_to_folder(const core::Scenario& scenario, const std::filesystem::path& dir,
                                 const std::optional<std::string>& controller_name) {
  ClosedLoop loop(scenario, controller_name);
  plant::Plant& plant = loop.plant();
  plant::RunOutput output(dir, scenario);
  output.write(plant.measure());
  const auto start = std::chrono::steady_clock::now();
  while (!loop.finished()) {
    loop.step();
    if (plant.tick() % plant.timing().ticks_per_output == 0) output.write(plant.measure());
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  output.finish(plant.measure(), plant.integrator().stats(), plant.initial_equilibrium(), wall_s, "completed");
  return wall_s;
}

}  // namespace tecs::loop
