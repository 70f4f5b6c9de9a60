#include "tecs/plant/initial_state.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "tecs/core/constants.hpp"
#include "tecs/core/orbit_geometry.hpp"

namespace tecs::plant {

InitialState make_initial_state(const core::Scenario& scenario) { return make_initial_state(core::expand_beads(scenario)); }

InitialState make_initial_state(const core::BeadChain& beads) {
  const core::Scenario& sc = beads.chain;
  InitialState init;
  const RadialEquilibrium eq = beads.has_beads ? core::solve_bead_chain_equilibrium(beads) : core::solve_radial_equilibrium(sc);
  init.equilibrium = beads.has_beads ? core::collapse_beads(beads, eq) : eq;
  const double radius_m = core::kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  const core::InertialState cm = core::circular_orbit_state(radius_m, sc.orbit.inclination_rad, sc.orbit.raan_rad,
                                                            sc.orbit.argument_of_latitude_rad, eq.rate_rad_per_s);
  const Eigen::Matrix3d eci_from_orf = core::eci_from_orbital_frame(cm.position_m, cm.velocity_m_per_s);
  const Eigen::Vector3d spin = eq.rate_rad_per_s * core::orbit_normal(sc.orbit.inclination_rad, sc.orbit.raan_rad);

  // Unit vector up the chain in ORF axes, tilted by theta (in plane) and phi (out of plane).
  const double th = sc.initial.libration_in_plane_rad;
  const double ph = sc.initial.libration_out_of_plane_rad;
  const Eigen::Vector3d up_orf(std::sin(th) * std::cos(ph), std::sin(ph), -std::cos(th) * std::cos(ph));

  const std::size_t n = sc.bodies.size();
  std::vector<Eigen::Vector3d> r(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = cm.position_m + eci_from_orf * (eq.offsets_m[i] * up_orf);
    v[i] = spin.cross(r[i]);  // at rest in the frame turning with the orbit
    const auto offset = sc.initial.velocity_offsets_m_per_s.find(sc.bodies[i].name);
    if (offset != sc.initial.velocity_offsets_m_per_s.end()) v[i] += eci_from_orf * offset->second;
  }
  // ChainModel's layout [r..., v..., T...]: every segment at the initial tether temperature.
  const std::size_t s = sc.segments.size();
  init.state.resize(static_cast<Eigen::Index>(6 * n + s));
  for (std::size_t i = 0; i < n; ++i) {
    init.state.segment<3>(static_cast<Eigen::Index>(3 * i)) = r[i];
    init.state.segment<3>(static_cast<Eigen::Index>(3 * (n + i))) = v[i];
  }
  for (std::size_t j = 0; j < s; ++j) init.state[static_cast<Eigen::Index>(6 * n + j)] = sc.initial.tether_temperature_K;
  return init;
}

}  // namespace tecs::plant
