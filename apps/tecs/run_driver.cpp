#include "run_driver.hpp"

#include <chrono>
#include <csignal>
#include <exception>
#include <iostream>

#include <unistd.h>

#include "progress.hpp"
#include "tecs/plant/run_output.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::apps {

int drive_run(const RunDriverOptions& opt, const core::Scenario& scenario, plant::Plant& plant, const std::function<void()>& step) {
  plant::RunOutput output(opt.out_dir, scenario);
  const exec::StopOnSignal stop_on_signal;
  Progress progress(!opt.quiet && isatty(STDERR_FILENO), static_cast<double>(plant.timing().duration_ns) * 1e-9);
  const auto start = std::chrono::steady_clock::now();
  auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  const std::int64_t ticks = plant.timing().ticks;
  const std::int64_t per_output = plant.timing().ticks_per_output;
  output.write(plant.measure());
  std::string status = "completed";
  try {
    while (plant.tick() < ticks) {
      if (exec::stop_requested()) {
        status = "interrupted at tick " + std::to_string(plant.tick());
        break;
      }
      step();
      if (plant.tick() % per_output == 0) {
        output.write(plant.measure());
        progress.update(plant.time_s(), wall_s());
      }
    }
  } catch (const std::exception& e) {
    status = std::string("failed: ") + e.what();
  }
  progress.finish();
  output.finish(plant.measure(), plant.integrator().stats(), plant.initial_equilibrium(), wall_s(), status);
  const std::string what = fmt::format("{}: {}, {} s simulated in {:.3f} s wall; output: {} (timeseries.csv, summary.json)", scenario.name,
                                       status, plant.time_s(), wall_s(), output.dir().string());
  if (status == "completed") {
    exec::log::info("{}", what);
  } else {
    exec::log::error("{}", what);
  }
  return status == "completed" ? 0 : 1;
}

}  // namespace tecs::apps
