// The bare plant at its own pace (issue 17, item 6): `tecs sim` of the station keeping with
// every environment model on, integrated tick by tick with RK4 and dopri45, and with dopri45
// stepping across the ticks (Plant::run_free_to: dense output at each output interval,
// terminator crossings located inside the steps). Each against a reference, RK4 at 0.01 s with
// the density evaluated at every stage: the largest difference over the output samples of the
// Station's and the elevator's specific force (any SBRF component) and of the elevator's
// position from the CM, and of the terminator crossing times. Prints a Markdown table.
//
//   build/bin/free_stepping_bench [SCENARIO.yaml] [--orbits N]     (default 3 orbits, ~1 min)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "tecs/core/constants.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/plant/plant.hpp"

namespace {

using tecs::core::Scenario;
using Method = tecs::core::IntegratorSettings::Method;
using Density = tecs::core::Environment::DensityUpdate;

struct Samples {
  std::vector<tecs::plant::Measurements> at_outputs;
  std::vector<double> terminator_s;
  double wall_s = 0.0;
  tecs::plant::IntegratorStats stats;
};

struct Variant {
  std::string name;
  Method method;
  double step_s;
  double rtol;
  double atol_m;
  Density density;
  bool free;
};

Samples run(const Scenario& base, const Variant& v) {
  Scenario sc = base;
  sc.simulation.integrator.method = v.method;
  sc.simulation.integrator.step_s = v.step_s;
  sc.simulation.integrator.relative_tolerance = v.rtol;
  sc.simulation.integrator.absolute_tolerance_m = v.atol_m;
  sc.environment.density_update = v.density;
  tecs::plant::Plant plant(sc);
  Samples out;
  out.at_outputs.push_back(plant.measure());
  const std::int64_t per_output = plant.timing().ticks_per_output, ticks = plant.timing().ticks;
  const auto start = std::chrono::steady_clock::now();
  while (plant.tick() < ticks) {
    const std::int64_t next = std::min(ticks, (plant.tick() / per_output + 1) * per_output);
    if (v.free)
      plant.run_free_to(next);
    else
      while (plant.tick() < next) plant.step();
    out.at_outputs.push_back(plant.measure());
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.stats = plant.integrator().stats();
  for (const auto& e : plant.terminator_events()) out.terminator_s.push_back(e.time_s);
  return out;
}

double max_difference(const Samples& a, const Samples& ref,
                      const std::function<double(const tecs::plant::Measurements&, const tecs::plant::Measurements&)>& d) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.at_outputs.size(), ref.at_outputs.size()); ++i) {
    worst = std::max(worst, d(a.at_outputs[i], ref.at_outputs[i]));
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(TECS_SOURCE_DIR) + "/scenarios/station_keeping.yaml";
  double orbits = 3.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--orbits" && i + 1 < argc)
      orbits = std::atof(argv[++i]);
    else if (!a.empty() && a[0] != '-')
      path = a;
    else {
      std::fprintf(stderr, "usage: free_stepping_bench [SCENARIO.yaml] [--orbits N]\n");
      return 2;
    }
  }
  Scenario sc = tecs::core::load_scenario(path);
  const double period_s =
      2.0 * tecs::core::kPi /
      std::sqrt(tecs::core::kEarthMu_m3_per_s2 / std::pow(tecs::core::kEarthEquatorialRadius_m + sc.orbit.altitude_m, 3));
  sc.simulation.duration_s = std::round(orbits * period_s / sc.simulation.output_interval_s) * sc.simulation.output_interval_s;
  const std::size_t station = tecs::core::reference_body_index(sc);
  const std::size_t elevator = station + 1;

  const Variant reference{"RK4 0.01 s, density every stage (reference)", Method::rk4, 0.01, 0, 0, Density::evaluation, false};
  const std::vector<Variant> variants = {
      {"RK4 0.1 s, density per tick (as shipped)", Method::rk4, 0.1, 0, 0, Density::tick, false},
      {"RK4 0.1 s, density every stage", Method::rk4, 0.1, 0, 0, Density::evaluation, false},
      {"dopri45 rtol 1e-10 atol 1e-6 m, every tick", Method::dopri45, 0.1, 1e-10, 1e-6, Density::evaluation, false},
      {"dopri45 rtol 1e-10 atol 1e-6 m, across ticks", Method::dopri45, 0.1, 1e-10, 1e-6, Density::evaluation, true},
      {"dopri45 rtol 1e-12 atol 1e-7 m, across ticks", Method::dopri45, 0.1, 1e-12, 1e-7, Density::evaluation, true},
      {"dopri45 rtol 1e-13 atol 1e-8 m, across ticks", Method::dopri45, 0.1, 1e-13, 1e-8, Density::evaluation, true},
      {"dopri45 rtol 1e-14 atol 1e-9 m, across ticks", Method::dopri45, 0.1, 1e-14, 1e-9, Density::evaluation, true},
  };
  const Samples ref = run(sc, reference);
  std::printf("%s, %.0f s (%.3g orbits), outputs every %g s; reference %s: %.2f s wall\n\n", sc.name.c_str(), sc.simulation.duration_s,
              orbits, sc.simulation.output_interval_s, reference.name.c_str(), ref.wall_s);
  std::printf(
      "| integration | wall [s] | x real time | steps (rejected) | derivative evaluations | max diff. Station "
      "specific force [g] | elevator [g] | elevator position [m] | terminator times [s] |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  const double g0 = tecs::core::kStandardGravity_m_per_s2;
  for (const Variant& v : variants) {
    const Samples s = run(sc, v);
    auto force = [&](std::size_t body) {
      return max_difference(s, ref, [&](const auto& a, const auto& b) {
        return (a.bodies[body].specific_force_sbrf_m_per_s2 - b.bodies[body].specific_force_sbrf_m_per_s2).cwiseAbs().maxCoeff() / g0;
      });
    };
    const double position = max_difference(s, ref, [&](const auto& a, const auto& b) {
      return (a.bodies[elevator].position_cmrf_m - b.bodies[elevator].position_cmrf_m).norm();
    });
    double terminator = s.terminator_s.size() == ref.terminator_s.size() ? 0.0 : INFINITY;
    for (std::size_t i = 0; i < std::min(s.terminator_s.size(), ref.terminator_s.size()); ++i) {
      terminator = std::max(terminator, std::abs(s.terminator_s[i] - ref.terminator_s[i]));
    }
    std::printf("| %s | %.3f | %.0f | %lld (%lld) | %lld | %.2e | %.2e | %.2e | %.1e |\n", v.name.c_str(), s.wall_s,
                sc.simulation.duration_s / s.wall_s, static_cast<long long>(s.stats.accepted_steps),
                static_cast<long long>(s.stats.rejected_steps), static_cast<long long>(s.stats.derivative_evaluations), force(station),
                force(elevator), position, terminator);
    std::fflush(stdout);
  }
  return 0;
}
