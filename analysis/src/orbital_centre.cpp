#include "tecs/analysis/orbital_centre.hpp"

#include <cmath>

#include "tecs/core/constants.hpp"

namespace tecs::analysis {

namespace {
double orbit_radius_m(const core::Scenario& sc) { return core::kEarthEquatorialRadius_m + sc.orbit.altitude_m; }
}  // namespace

OrbitalRate orbital_rate(const RunData& run) {
  if (run.scenario) {
    const double r = orbit_radius_m(*run.scenario);
    return {std::sqrt(core::kEarthMu_m3_per_s2 / (r * r * r)),
            "sqrt(mu/R0^3), R0 = " + std::to_string(r / 1e3) + " km (equatorial radius + the scenario's altitude)"};
  }
  if (run.orbital_rate_rad_per_s) return {*run.orbital_rate_rad_per_s, "the run's initial orbital rate (summary.json)"};
  throw RunDataError(run.source +
                     ": the orbital rate is unknown: neither the scenario nor summary.json's "
                     "initial_equilibrium.rate_rad_per_s could be read (give the scenario with --scenario)");
}

std::optional<std::vector<double>> orbital_centre_below_cm_m(const RunData& run) {
  if (!run.scenario) return std::nullopt;
  const core::Scenario& sc = *run.scenario;
  const double r0 = orbit_radius_m(sc);
  double total_mass = 0.0;
  for (const auto& b : sc.bodies) total_mass += b.mass_kg;
  std::vector<double> offset(run.rows(), 0.0);
  for (const auto& b : sc.bodies) {
    const auto& z = run.column(b.name + ".cmrf_z", "m");
    for (std::size_t i = 0; i < offset.size(); ++i) offset[i] += b.mass_kg * z[i] * z[i];
  }
  for (double& o : offset) o /= total_mass * r0;
  return offset;
}

}  // namespace tecs::analysis
