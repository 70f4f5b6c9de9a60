#include "tecs/core/radial_equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tecs/core/bead_chain.hpp"
#include "tecs/core/constants.hpp"
#include "tecs/core/signals.hpp"

namespace tecs::core {

double axial_stiffness(const TetherMaterial& material) {
  return material.youngs_modulus_Pa * kPi * material.diameter_m * material.diameter_m / 4.0;
}

namespace {
double thermal_factor(const Segment& seg, double temperature_K) {
  return 1.0 + seg.material.thermal_expansion_per_K * (temperature_K - seg.material.reference_temperature_K);
}
}  // namespace

RadialEquilibrium solve_chain_equilibrium(const Scenario& sc, std::size_t lowest_links) {
  const std::size_t n = sc.bodies.size();
  const std::size_t s = sc.segments.size();
  if (n < 1 || s + 1 != n) throw std::invalid_argument("solve_radial_equilibrium: N bodies need N-1 segments");
  const double radius_m = kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  const double temperature_K = sc.initial.tether_temperature_K;
  const bool stretch = sc.initial.tethers == InitialConditions::Tethers::equilibrium;

  RadialEquilibrium eq;
  eq.stretched_length_m.resize(s);
  eq.deployed_length_m.resize(s);
  eq.tension_N.assign(s, 0.0);
  eq.offsets_m.resize(n);
  std::vector<double> natural_m(s);  // at the initial temperature
  for (std::size_t j = 0; j < s; ++j) {
    const auto& seg = sc.segments[j];
    if (seg.natural_length_m) {
      natural_m[j] = *seg.natural_length_m * thermal_factor(seg, temperature_K);
      eq.stretched_length_m[j] = natural_m[j];
    } else if (seg.stretched_length_m) {
      eq.stretched_length_m[j] = *seg.stretched_length_m;
    } else {
      throw std::invalid_argument("segment " + seg.name + ": neither natural nor stretched length given");
    }
  }
  double total_mass_kg = 0.0;
  for (const auto& b : sc.bodies) total_mass_kg += b.mass_kg;

  // Centre of mass at the Station: the lowest tether's length is the unknown, shared equally
  // by its k links. Lengthening it by dL raises body i against body 0 by dL min(i, k)/k, so the
  // Station's (body s) height above the CM changes by
  //   dL [min(s, k)/k - sum_i m_i min(i, k) / (k M)]
  // (k = 1, s >= 1: dL m_0/M; the Station as body 0 itself: -dL (1 - m_0/M)).
  const bool place_cm = sc.initial.centre_of_mass_at_station && s > 0;
  const std::size_t station = reference_body_index(sc);
  const std::size_t k = std::min(std::max<std::size_t>(lowest_links, 1), s);
  auto raised = [k](std::size_t i) { return static_cast<double>(std::min(i, k)) / static_cast<double>(k); };
  double station_height_per_length = raised(station);
  for (std::size_t i = 0; i < n; ++i) station_height_per_length -= sc.bodies[i].mass_kg * raised(i) / total_mass_kg;

  std::vector<double> rho(n);
  constexpr int kMaxIterations = 100;
  constexpr double kConverged_m = 1e-9;
  for (eq.iterations = 1; eq.iterations <= kMaxIterations; ++eq.iterations) {
    // Geometry from the current lengths, CM at R0.
    double y = 0.0, first_moment = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) y += eq.stretched_length_m[i - 1];
      eq.offsets_m[i] = y;
      first_moment += sc.bodies[i].mass_kg * y;
    }
    const double cm_m = first_moment / total_mass_kg;
    double gravity_sum = 0.0, centrifugal_sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      eq.offsets_m[i] -= cm_m;
      rho[i] = radius_m + eq.offsets_m[i];
      gravity_sum += sc.bodies[i].mass_kg * kEarthMu_m3_per_s2 / (rho[i] * rho[i]);
      centrifugal_sum += sc.bodies[i].mass_kg * rho[i];
    }
    const double w2 = gravity_sum / centrifugal_sum;
    eq.rate_rad_per_s = std::sqrt(w2);
    if (s == 0) break;
    // Tensions from the top down.
    double tension = 0.0;
    for (std::size_t i = n - 1; i >= 1; --i) {
      tension += sc.bodies[i].mass_kg * (w2 * rho[i] - kEarthMu_m3_per_s2 / (rho[i] * rho[i]));
      eq.tension_N[i - 1] = tension;
    }
    double change_m = 0.0;
    if (place_cm) {
      const double link_change_m = -eq.offsets_m[station] / station_height_per_length / static_cast<double>(k);
      change_m = std::abs(eq.offsets_m[station]);
      for (std::size_t j = 0; j < k; ++j) {
        if (sc.segments[j].natural_length_m)
          natural_m[j] += link_change_m;
        else
          eq.stretched_length_m[j] += link_change_m;
        if (!(natural_m[j] > 0.0) && sc.segments[j].natural_length_m) {
          throw std::invalid_argument("segment " + sc.segments[j].name + ": no positive length puts the centre of mass at the Station");
        }
        if (!stretch && sc.segments[j].natural_length_m) eq.stretched_length_m[j] = natural_m[j];
      }
    }
    for (std::size_t j = 0; j < s; ++j) {
      const auto& seg = sc.segments[j];
      if (eq.tension_N[j] < 0.0 && stretch) {
        throw std::invalid_argument("segment " + seg.name + " would be in compression (" + std::to_string(eq.tension_N[j]) +
                                    " N) at equilibrium: a tether cannot hold this configuration");
      }
      if (seg.natural_length_m && stretch) {
        const double target = natural_m[j] * (1.0 + eq.tension_N[j] / axial_stiffness(seg.material));
        change_m = std::max(change_m, std::abs(target - eq.stretched_length_m[j]));
        eq.stretched_length_m[j] = target;
      }
    }
    if (change_m < kConverged_m) break;
  }
  if (eq.iterations > kMaxIterations) throw std::runtime_error("solve_radial_equilibrium: did not converge");

  for (std::size_t j = 0; j < s; ++j) {
    const auto& seg = sc.segments[j];
    if (seg.natural_length_m) {
      eq.deployed_length_m[j] = (j < k && place_cm) ? natural_m[j] / thermal_factor(seg, temperature_K) : *seg.natural_length_m;
      if (!stretch) eq.tension_N[j] = 0.0;
    } else {
      const double natural_now_m = eq.stretched_length_m[j] / (1.0 + eq.tension_N[j] / axial_stiffness(seg.material));
      eq.deployed_length_m[j] = natural_now_m / thermal_factor(seg, temperature_K);
    }
  }
  return eq;
}

RadialEquilibrium solve_bead_chain_equilibrium(const BeadChain& beads) {
  return solve_chain_equilibrium(beads.chain, beads.link_count.empty() ? 1 : beads.link_count.front());
}

RadialEquilibrium solve_radial_equilibrium(const Scenario& sc) {
  const BeadChain beads = expand_beads(sc);
  if (!beads.has_beads) return solve_chain_equilibrium(sc, 1);
  return collapse_beads(beads, solve_bead_chain_equilibrium(beads));
}

RadialEquilibrium collapse_beads(const BeadChain& beads, const RadialEquilibrium& nodes) {
  RadialEquilibrium eq;
  eq.rate_rad_per_s = nodes.rate_rad_per_s;
  eq.iterations = nodes.iterations;
  for (std::size_t node : beads.body_node) eq.offsets_m.push_back(nodes.offsets_m[node]);
  for (std::size_t j = 0; j < beads.first_link.size(); ++j) {
    double stretched = 0.0, deployed = 0.0;
    for (std::size_t l = beads.first_link[j]; l < beads.first_link[j] + beads.link_count[j]; ++l) {
      stretched += nodes.stretched_length_m[l];
      deployed += nodes.deployed_length_m[l];
    }
    eq.stretched_length_m.push_back(stretched);
    eq.deployed_length_m.push_back(deployed);
    eq.tension_N.push_back(nodes.tension_N[beads.sensed_link[j]]);
  }
  return eq;
}

}  // namespace tecs::core
