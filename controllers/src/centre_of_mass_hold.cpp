#include "tecs/controllers/centre_of_mass_hold.hpp"

#include <cmath>
#include <string>

#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/longitudinal_damper.hpp"
#include "tecs/core/radial_equilibrium.hpp"

namespace tecs::controllers {

double station_height_above_centre_of_mass(const core::SensorFrame& f, const ChainParameters& chain) {
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  double mass_kg = 0.0;
  for (std::size_t i = 0; i < chain.body_count(); ++i) {
    first_moment += chain.masses_kg[i] * f.bodies[i].position_m;
    mass_kg += chain.masses_kg[i];
  }
  for (std::size_t j = 0; j < chain.tether_masses_kg.size(); ++j) {  // a tether with mass, straight between its bodies
    first_moment += chain.tether_masses_kg[j] * 0.5 * (f.bodies[j].position_m + f.bodies[j + 1].position_m);
    mass_kg += chain.tether_masses_kg[j];
  }
  const Eigen::Vector3d up = (f.bodies.back().position_m - f.bodies.front().position_m).normalized();
  const Eigen::Vector3d cm_from_station = first_moment / mass_kg;
  // Positions are relative to the Station: the Station is at -cm_from_station from the CM.
  return -cm_from_station.dot(up);
}

double station_height_per_length(const ChainParameters& chain, std::size_t j) {
  double total_kg = 0.0, below_kg = 0.0;
  for (std::size_t i = 0; i < chain.body_count(); ++i) {
    total_kg += chain.masses_kg[i];
    if (i <= j) below_kg += chain.masses_kg[i];
  }
  // Paying out segment j lowers bodies 0..j against bodies j+1.. .
  if (j < chain.reference_body) return below_kg / total_kg;  // the Station is above: the CM goes down
  return -(total_kg - below_kg) / total_kg;                  // the Station is below: the CM goes up
}

double counterweight_rate(std::span<const double> rates, const ChainParameters& chain) {
  double rise_m_per_s = 0.0;
  for (std::size_t j = 1; j < rates.size(); ++j) rise_m_per_s += station_height_per_length(chain, j) * rates[j];
  return -rise_m_per_s / station_height_per_length(chain, 0);
}

CentreOfMassHold::CentreOfMassHold(const core::Scenario& sc, const ChainParameters& chain) {
  if (!sc.control.centre_of_mass_hold) return;
  if (chain.segment_count() == 0 || !chain.has_reel[0]) {
    throw ControlError("control.centre_of_mass_hold needs a reel on the lowest segment");
  }
  station_height_per_length_ = station_height_per_length(chain, 0);
  time_constant_s_ = sc.control.centre_of_mass_time_constant_s;
  const core::RadialEquilibrium eq = core::solve_radial_equilibrium(sc);
  lowest_frequency_rad_per_s_ = longitudinal_frequency(chain.axial_stiffness_N[0], eq.deployed_length_m[0], chain.reduced_mass_kg(0));
  const double loss = 1.0 / (2.0 * lowest_frequency_rad_per_s_ * time_constant_s_);
  if (loss > kMaxDampingRatioLoss) {
    throw ControlError("control.centre_of_mass_time_constant_s " + std::to_string(time_constant_s_) + " s would take " +
                       std::to_string(loss) + " from the damping ratio of " + sc.segments[0].name +
                       " (w = " + std::to_string(lowest_frequency_rad_per_s_) + " rad/s); give at least " +
                       std::to_string(1.0 / (2.0 * lowest_frequency_rad_per_s_ * kMaxDampingRatioLoss)) + " s");
  }
  enabled_ = true;
}

double CentreOfMassHold::rate_m_per_s(const core::SensorFrame& f, const ChainParameters& chain) const {
  if (!enabled_) return 0.0;
  const double strain = f.segments[0].tension_N / chain.axial_stiffness_N[0];
  const double stretched_per_natural = (1.0 + strain) / (1.0 - strain);
  return -station_height_above_centre_of_mass(f, chain) / (station_height_per_length_ * stretched_per_natural * time_constant_s_);
}

}  // namespace tecs::controllers
