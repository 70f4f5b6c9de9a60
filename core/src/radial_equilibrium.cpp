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

namespace {

std::size_t checked_body_count(const Scenario& sc) {
  const std::size_t n = sc.bodies.size();
  if (n < 1 || sc.segments.size() + 1 != n) throw std::invalid_argument("solve_radial_equilibrium: N bodies need N-1 segments");
  return n;
}

// The radial equilibrium of one chain, solved by fixed-point iteration: each pass the geometry
// from the current lengths (CM at R0), the orbital rate, the tensions from the top down, the
// lowest tether moved to put the CM at the Station, each segment stretched by its tension.
class ChainSolve {
 public:
  ChainSolve(const Scenario& sc, std::size_t lowest_links)
      : sc_(sc),
        n_(checked_body_count(sc)),
        s_(sc.segments.size()),
        radius_m_(kEarthEquatorialRadius_m + sc.orbit.altitude_m),
        temperature_K_(sc.initial.tether_temperature_K),
        stretch_(sc.initial.tethers == InitialConditions::Tethers::equilibrium),
        place_cm_(sc.initial.centre_of_mass_at_station && s_ > 0),
        station_(reference_body_index(sc)),
        k_(std::min(std::max<std::size_t>(lowest_links, 1), s_)),
        natural_m_(s_),
        rho_(n_) {}
  RadialEquilibrium solve();

 private:
  void initial_lengths();
  double station_height_per_length() const;
  double orbital_rate_squared();
  void tensions_top_down(double w2);
  double move_lowest_links(double station_height_per_length);
  double stretch_by_tension(double change_m);
  void deployed_lengths();

  const Scenario& sc_;
  const std::size_t n_, s_;
  const double radius_m_, temperature_K_;
  const bool stretch_, place_cm_;
  const std::size_t station_, k_;
  RadialEquilibrium eq_;
  std::vector<double> natural_m_;  // at the initial temperature
  std::vector<double> rho_;
  double total_mass_kg_ = 0.0;
};

void ChainSolve::initial_lengths() {
  eq_.stretched_length_m.resize(s_);
  eq_.deployed_length_m.resize(s_);
  eq_.tension_N.assign(s_, 0.0);
  eq_.offsets_m.resize(n_);
  for (std::size_t j = 0; j < s_; ++j) {
    const auto& seg = sc_.segments[j];
    if (seg.natural_length_m) {
      natural_m_[j] = *seg.natural_length_m * thermal_factor(seg, temperature_K_);
      eq_.stretched_length_m[j] = natural_m_[j];
    } else if (seg.stretched_length_m) {
      eq_.stretched_length_m[j] = *seg.stretched_length_m;
    } else {
      throw std::invalid_argument("segment " + seg.name + ": neither natural nor stretched length given");
    }
  }
  for (const auto& b : sc_.bodies) total_mass_kg_ += b.mass_kg;
}

// Centre of mass at the Station: the lowest tether's length is the unknown, shared equally by
// its k links. Lengthening it by dL raises body i against body 0 by dL min(i, k)/k, so the
// Station's (body s) height above the CM changes by
//   dL [min(s, k)/k - sum_i m_i min(i, k) / (k M)]
// (k = 1, s >= 1: dL m_0/M; the Station as body 0 itself: -dL (1 - m_0/M)).
double ChainSolve::station_height_per_length() const {
  auto raised = [this](std::size_t i) { return static_cast<double>(std::min(i, k_)) / static_cast<double>(k_); };
  double per_length = raised(station_);
  for (std::size_t i = 0; i < n_; ++i) per_length -= sc_.bodies[i].mass_kg * raised(i) / total_mass_kg_;
  return per_length;
}

// Geometry from the current lengths, CM at R0; the rate that balances gravity in the whole.
double ChainSolve::orbital_rate_squared() {
  double y = 0.0, first_moment = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    if (i > 0) y += eq_.stretched_length_m[i - 1];
    eq_.offsets_m[i] = y;
    first_moment += sc_.bodies[i].mass_kg * y;
  }
  const double cm_m = first_moment / total_mass_kg_;
  double gravity_sum = 0.0, centrifugal_sum = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    eq_.offsets_m[i] -= cm_m;
    rho_[i] = radius_m_ + eq_.offsets_m[i];
    gravity_sum += sc_.bodies[i].mass_kg * kEarthMu_m3_per_s2 / (rho_[i] * rho_[i]);
    centrifugal_sum += sc_.bodies[i].mass_kg * rho_[i];
  }
  return gravity_sum / centrifugal_sum;
}

void ChainSolve::tensions_top_down(double w2) {
  double tension = 0.0;
  for (std::size_t i = n_ - 1; i >= 1; --i) {
    tension += sc_.bodies[i].mass_kg * (w2 * rho_[i] - kEarthMu_m3_per_s2 / (rho_[i] * rho_[i]));
    eq_.tension_N[i - 1] = tension;
  }
}

// The lowest tether's k links moved to put the CM at the Station; returns how far it was off.
double ChainSolve::move_lowest_links(double station_height_per_length) {
  if (!place_cm_) return 0.0;
  const double link_change_m = -eq_.offsets_m[station_] / station_height_per_length / static_cast<double>(k_);
  for (std::size_t j = 0; j < k_; ++j) {
    if (sc_.segments[j].natural_length_m)
      natural_m_[j] += link_change_m;
    else
      eq_.stretched_length_m[j] += link_change_m;
    if (!(natural_m_[j] > 0.0) && sc_.segments[j].natural_length_m) {
      throw std::invalid_argument("segment " + sc_.segments[j].name + ": no positive length puts the centre of mass at the Station");
    }
    if (!stretch_ && sc_.segments[j].natural_length_m) eq_.stretched_length_m[j] = natural_m_[j];
  }
  return std::abs(eq_.offsets_m[station_]);
}

// Each segment stretched by its tension; returns the largest change of this pass.
double ChainSolve::stretch_by_tension(double change_m) {
  for (std::size_t j = 0; j < s_; ++j) {
    const auto& seg = sc_.segments[j];
    if (eq_.tension_N[j] < 0.0 && stretch_) {
      throw std::invalid_argument("segment " + seg.name + " would be in compression (" + std::to_string(eq_.tension_N[j]) +
                                  " N) at equilibrium: a tether cannot hold this configuration");
    }
    if (seg.natural_length_m && stretch_) {
      const double target = natural_m_[j] * (1.0 + eq_.tension_N[j] / axial_stiffness(seg.material));
      change_m = std::max(change_m, std::abs(target - eq_.stretched_length_m[j]));
      eq_.stretched_length_m[j] = target;
    }
  }
  return change_m;
}

void ChainSolve::deployed_lengths() {
  for (std::size_t j = 0; j < s_; ++j) {
    const auto& seg = sc_.segments[j];
    if (seg.natural_length_m) {
      eq_.deployed_length_m[j] = (j < k_ && place_cm_) ? natural_m_[j] / thermal_factor(seg, temperature_K_) : *seg.natural_length_m;
      if (!stretch_) eq_.tension_N[j] = 0.0;
    } else {
      const double natural_now_m = eq_.stretched_length_m[j] / (1.0 + eq_.tension_N[j] / axial_stiffness(seg.material));
      eq_.deployed_length_m[j] = natural_now_m / thermal_factor(seg, temperature_K_);
    }
  }
}

RadialEquilibrium ChainSolve::solve() {
  initial_lengths();
  const double per_length = station_height_per_length();
  constexpr int kMaxIterations = 100;
  constexpr double kConverged_m = 1e-9;
  for (eq_.iterations = 1; eq_.iterations <= kMaxIterations; ++eq_.iterations) {
    const double w2 = orbital_rate_squared();
    eq_.rate_rad_per_s = std::sqrt(w2);
    if (s_ == 0) break;
    tensions_top_down(w2);
    const double change_m = stretch_by_tension(move_lowest_links(per_length));
    if (change_m < kConverged_m) break;
  }
  if (eq_.iterations > kMaxIterations) throw std::runtime_error("solve_radial_equilibrium: did not converge");
  deployed_lengths();
  return eq_;
}

}  // namespace

RadialEquilibrium solve_chain_equilibrium(const Scenario& sc, std::size_t lowest_links) { return ChainSolve(sc, lowest_links).solve(); }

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
