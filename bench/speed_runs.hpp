#pragma once
// Shared by the benchmarks: runs a scenario's plant to its end several times with held
// commands, the derived outputs computed every output interval, and reports the speed of each
// run in simulated seconds per wall second, and per second of this process's CPU time (the
// same on an idle core; the steadier of the two when other work shares the machine).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "tecs/core/scenario.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::bench {

struct SpeedRuns {
  std::vector<double> speeds;            //!< x real time (wall clock), one per run, sorted
  std::vector<double> cpu_speeds;        //!< simulated s per CPU s of the process, one per run, sorted
  double checksum = 0.0;                 //!< sum of the first segment's tension over the outputs (keeps the work alive)
  std::size_t terminator_crossings = 0;  //!< of the last run
  double median() const { return speeds[speeds.size() / 2]; }
  double cpu_median() const { return cpu_speeds[cpu_speeds.size() / 2]; }
};

//! The scenario named by argv[1] (default: the shipped station keeping), integrated with RK4
//! at 0.1 s whatever it says, and the number of runs from argv[2] (default 5).
inline core::Scenario bench_scenario(int argc, char** argv, int& runs) {
  const std::string path = argc > 1 && argv[1][0] != '\0' ? argv[1] : std::string(TECS_SOURCE_DIR) + "/scenarios/station_keeping.yaml";
  runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  core::Scenario sc = core::load_scenario(path);
  sc.simulation.integrator.method = core::IntegratorSettings::Method::rk4;
  sc.simulation.integrator.step_s = 0.1;
  return sc;
}

inline SpeedRuns run_speed(const core::Scenario& sc, int runs) {
  SpeedRuns out;
  for (int r = 0; r < runs; ++r) {
    plant::Plant plant(sc);
    const auto ticks = plant.timing().ticks;
    const auto per_output = plant.timing().ticks_per_output;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    while (plant.tick() < ticks) {
      plant.step();
      if (plant.tick() % per_output == 0) out.checksum += plant.measure().segments[0].tension_N;
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    out.speeds.push_back(plant.time_s() / wall_s);
    out.cpu_speeds.push_back(plant.time_s() / cpu_s);
    out.terminator_crossings = plant.terminator_events().size();
    std::printf("run %d: %.0f s simulated in %.3f s wall (%.3f s CPU) = %.0fx real time (%.0fx per CPU second)\n", r + 1, plant.time_s(),
                wall_s, cpu_s, out.speeds.back(), out.cpu_speeds.back());
  }
  std::sort(out.speeds.begin(), out.speeds.end());
  std::sort(out.cpu_speeds.begin(), out.cpu_speeds.end());
  return out;
}

}  // namespace tecs::bench
