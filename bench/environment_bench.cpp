// Environment speed benchmark (issue 3): the paper's 20-orbit station keeping
// (scenarios/station_keeping.yaml, 112,300 s) with every environment model on -- J2, drag on
// the bodies and on the tether segments (the Jacchia-Roberts density of every body, evaluated as
// the scenario's environment.density_update says: the shipped file holds it over each tick),
// the scenario's shadow model, and the Eq. (2) thermal model of each segment integrated with
// the dynamics -- RK4 at 0.1 s, 10 Hz
// control ticks with held commands, derived outputs every output interval. Reports simulated
// seconds per wall second: median, min and max of several runs, on one core.
//
//   build/bin/environment_bench [SCENARIO.yaml] [RUNS]
#include <cstdio>

#include "speed_runs.hpp"

int main(int argc, char** argv) {
  int runs = 0;
  tecs::core::Scenario sc = tecs::bench::bench_scenario(argc, argv, runs);
  sc.environment.j2 = true;
  sc.environment.drag = true;
  sc.environment.tether_drag = true;
  sc.environment.thermal = true;

  const tecs::bench::SpeedRuns r = tecs::bench::run_speed(sc, runs);
  const bool conical = sc.environment.shadow_model == tecs::core::Environment::ShadowModel::conical;
  std::printf(
      "environment_bench: %s, rk4 0.1 s, J2 + drag + tether drag + thermal (%s shadow): median %.0fx real "
      "time (min %.0fx, max %.0fx, %d runs); per CPU second median %.0fx (min %.0fx, max %.0fx) "
      "[%zu terminator crossings, checksum %.6g]\n",
      sc.name.c_str(), conical ? "conical" : "cylindrical", r.median(), r.speeds.front(), r.speeds.back(), runs, r.cpu_median(),
      r.cpu_speeds.front(), r.cpu_speeds.back(), r.terminator_crossings, r.checksum);
  return 0;
}
