// Plant speed benchmark (issue: dynamics core): 20 orbits (112,300 s) of the paper's
// four-mass station keeping with full gravity (point mass + J2) and no other environment
// model, RK4 at 0.1 s, 10 Hz control ticks with held commands, derived outputs computed every
// output interval. Reports simulated seconds per wall second: median, min and max of several
// runs, on one core. The same run with every environment model on: environment_bench.
//
//   build/bin/plant_bench [SCENARIO.yaml] [RUNS]
#include <cstdio>

#include "speed_runs.hpp"

int main(int argc, char** argv) {
  int runs = 0;
  tecs::core::Scenario sc = tecs::bench::bench_scenario(argc, argv, runs);
  sc.environment.j2 = true;
  sc.environment.drag = false;
  sc.environment.thermal = false;
  sc.environment.tether_drag = false;

  const tecs::bench::SpeedRuns r = tecs::bench::run_speed(sc, runs);
  std::printf(
      "plant_bench: %s, rk4 0.1 s, J2 on: median %.0fx real time (min %.0fx, max %.0fx, %d runs); per CPU "
      "second median %.0fx (min %.0fx, max %.0fx) [checksum %.6g]\n",
      sc.name.c_str(), r.median(), r.speeds.front(), r.speeds.back(), runs, r.cpu_median(), r.cpu_speeds.front(), r.cpu_speeds.back(),
      r.checksum);
  return 0;
}
