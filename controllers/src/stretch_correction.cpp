#include "tecs/controllers/stretch_correction.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "tecs/controllers/control_error.hpp"
#include "tecs/core/radial_equilibrium.hpp"

namespace tecs::controllers {

double compensation_ratio(const ChainParameters& chain) { return chain.masses_kg[*chain.crawler_body] / chain.masses_kg.front(); }

namespace {

struct ChainAfter {
  double distance_m = 0.0;         //!< Station–elevator
  double lowest_deployed_m = 0.0;  //!< natural length of the lowest segment
};

// The chain after a natural travel of the elevator, at equilibrium.
ChainAfter chain_after(const core::Scenario& base, const ChainParameters& chain, const std::vector<double>& deployed_m, double travel_m,
                       bool compensate) {
  core::Scenario sc = base;
  const std::size_t c = *chain.crawler_body;
  for (std::size_t j = 0; j < sc.segments.size(); ++j) {
    sc.segments[j].stretched_length_m.reset();
    sc.segments[j].natural_length_m = deployed_m[j];
  }
  *sc.segments[c - 1].natural_length_m += travel_m;
  *sc.segments[c].natural_length_m -= travel_m;
  if (compensate) *sc.segments[0].natural_length_m += compensation_ratio(chain) * travel_m;
  sc.initial.tethers = core::InitialConditions::Tethers::equilibrium;
  // Where the reel controller holds the CM at the Station, the chain settles with it there.
  sc.initial.centre_of_mass_at_station = base.control.centre_of_mass_hold;
  const core::RadialEquilibrium eq = core::solve_radial_equilibrium(sc);
  return {std::abs(eq.offsets_m[c] - eq.offsets_m[chain.reference_body]), eq.deployed_length_m[0]};
}

double distance_after(const core::Scenario& base, const ChainParameters& chain, const std::vector<double>& deployed_m, double travel_m,
                      bool compensate) {
  return chain_after(base, chain, deployed_m, travel_m, compensate).distance_m;
}

}  // namespace

StretchCorrection correct_for_stretch(const core::Scenario& scenario, const ChainParameters& chain, const core::SensorFrame& now,
                                      double target_m, bool compensate) {
  if (!chain.crawler_body) throw ControlError("maneuver: the chain has no crawler (elevator) body");
  if (!std::isfinite(target_m) || !(target_m > 0.0)) {
    throw ControlError("maneuver: target distance must be finite and > 0 m, got " + std::to_string(target_m));
  }
  const std::size_t c = *chain.crawler_body;
  std::vector<double> deployed(now.segments.size());
  double mean_temperature_K = 0.0;
  for (std::size_t j = 0; j < deployed.size(); ++j) {
    deployed[j] = now.segments[j].deployed_length_m;
    mean_temperature_K += now.segments[j].temperature_K / static_cast<double>(deployed.size());
  }
  core::Scenario base = scenario;
  base.initial.tether_temperature_K = mean_temperature_K;

  // Reach: the elevator may not leave less than the minimum on either side of it.
  const double max_up = deployed[c] - kMinimumSegmentAfterManeuver_m;
  const double max_down = deployed[c - 1] - kMinimumSegmentAfterManeuver_m;
  const double reach_up = distance_after(base, chain, deployed, max_up, compensate);
  const double reach_down = distance_after(base, chain, deployed, -max_down, compensate);
  if (target_m > reach_up || target_m < reach_down) {
    throw ControlError("maneuver: target distance " + std::to_string(target_m) + " m is beyond the tether (the elevator can reach " +
                       std::to_string(reach_down) + " m to " + std::to_string(reach_up) + " m from the Station)");
  }

  StretchCorrection out;
  out.distance_before_m = distance_after(base, chain, deployed, 0.0, compensate);
  // Secant on f(D) = distance_after(D) - target, from the uncorrected guess.
  double d0 = 0.0, f0 = out.distance_before_m - target_m;
  if (std::abs(f0) <= 1e-6) {
    out.distance_after_m = out.distance_before_m;
    out.lowest_segment_per_travel = compensate ? compensation_ratio(chain) : 0.0;
    return out;  // already there
  }
  double d1 = target_m - out.distance_before_m;
  double f1 = distance_after(base, chain, deployed, d1, compensate) - target_m;
  for (out.iterations = 1; out.iterations < 50 && std::abs(f1) > 1e-6; ++out.iterations) {
    const double d2 = d1 - f1 * (d1 - d0) / (f1 - f0);
    d0 = d1;
    f0 = f1;
    d1 = d2;
    f1 = distance_after(base, chain, deployed, d1, compensate) - target_m;
  }
  if (std::abs(f1) > 1e-6) throw ControlError("maneuver: the stretch correction did not converge");
  out.natural_travel_m = d1;
  out.distance_after_m = f1 + target_m;
  if (compensate) {
    out.lowest_segment_per_travel = compensation_ratio(chain);
    if (base.control.centre_of_mass_hold) {
      const double lowest_after_m = chain_after(base, chain, deployed, d1, compensate).lowest_deployed_m;
      const double lowest_now_m = chain_after(base, chain, deployed, 0.0, compensate).lowest_deployed_m;
      out.lowest_segment_per_travel = (lowest_after_m - lowest_now_m) / d1;
    }
  }
  return out;
}

}  // namespace tecs::controllers
