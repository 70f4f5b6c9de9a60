// Tethers with mass, the cost (issue 17, item 2): the environment benchmark's run (the shipped
// station keeping, J2, drag on the bodies and the tethers, the Eq. (2) thermal model; held
// commands) with N beads on every segment, N = 0, 1, 2, 5, 10, each with RK4 and with the
// leapfrog at the longest step that divides the 0.1 s tick and keeps omega h within the
// method's bound on the stiffest link (plant/bead_links.hpp: 2.5 and 1.8). Prints a Markdown
// table of x real time against N.
//
//   build/bin/bead_bench [SCENARIO.yaml] [RUNS] [ORBITS]     (default: the shipped station keeping, 3 runs, 2 orbits)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "speed_runs.hpp"
#include "tecs/plant/bead_links.hpp"

namespace {

//! The longest step dividing the control period with omega h within the method's bound on
//! every beaded link [s].
double stable_step_s(const tecs::core::Scenario& sc) {
  const double period_s = 1.0 / sc.simulation.control_rate_Hz;
  double omega = 0.0;
  for (const auto& s : sc.segments) {
    if (s.beads > 0) omega = std::max(omega, tecs::plant::highest_link_mode_rad_per_s(s));
  }
  const double bound = tecs::plant::stable_omega_step(sc.simulation.integrator.method);
  const double steps = omega > 0.0 ? std::ceil(period_s * omega / bound) : 1.0;
  return period_s / steps;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 0;
  tecs::core::Scenario base = tecs::bench::bench_scenario(std::min(argc, 3), argv, runs);
  if (argc < 3) runs = 3;
  const double orbits = argc > 3 ? std::atof(argv[3]) : 2.0;
  base.environment.j2 = base.environment.drag = base.environment.tether_drag = base.environment.thermal = true;
  base.simulation.duration_s = std::round(orbits * 5615.0 / base.simulation.output_interval_s) * base.simulation.output_interval_s;
  std::printf(
      "| beads per segment | nodes | integrator, step [s] | x real time (median of %d) | per CPU second | cost per "
      "simulated s vs no beads (RK4) |\n|---|---|---|---|---|---|\n",
      runs);
  double base_cost = 0.0;
  using Method = tecs::core::IntegratorSettings::Method;
  for (std::size_t n : {0u, 1u, 2u, 5u, 10u}) {
    for (Method method : {Method::rk4, Method::leapfrog}) {
      tecs::core::Scenario sc = base;
      for (auto& s : sc.segments) s.beads = n;
      sc.simulation.integrator.method = method;
      sc.simulation.integrator.step_s = stable_step_s(sc);
      const tecs::bench::SpeedRuns r = tecs::bench::run_speed(sc, runs);
      const double cost = 1.0 / r.cpu_median();
      if (n == 0 && method == Method::rk4) base_cost = cost;
      std::printf("| %zu | %zu | %s %.4g | %.0f | %.0f | %.1fx |\n", n, sc.bodies.size() + n * sc.segments.size(),
                  method == Method::rk4 ? "RK4" : "leapfrog", sc.simulation.integrator.step_s, r.median(), r.cpu_median(),
                  cost / base_cost);
      std::fflush(stdout);
    }
  }
  return 0;
}
