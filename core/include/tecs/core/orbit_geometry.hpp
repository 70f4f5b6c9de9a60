#pragma once
// Orbit geometry shared by plant and controllers: circular orbits and the orbiting frame.
//
// Frames (the paper's "Equations of Motion", Fig. 3):
//  - IRF (here "ECI"): X to the vernal equinox, Z to the North Pole, Y completing the triad.
//  - ORF/CMRF: x along the orbital velocity, z along the local vertical toward the Earth,
//    y = z × x (so y points along minus the orbit normal). CMRF has its origin at the
//    instantaneous system centre of mass; this code builds it from the CM's r and v.

#include <Eigen/Core>

namespace tecs::core {

struct InertialState {
  Eigen::Vector3d position_m;        //!< ECI [m]
  Eigen::Vector3d velocity_m_per_s;  //!< ECI [m/s]
};

//! Columns are the ORF axes x, y, z expressed in ECI, for a point at r moving with v.
//! x is the component of v normal to r (so the frame is defined for any non-radial v).
Eigen::Matrix3d eci_from_orbital_frame(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s);

//! Unit orbit normal (h / |h|) in ECI for inclination i and right ascension of node raan.
Eigen::Vector3d orbit_normal(double inclination_rad, double raan_rad);

//! Position on a circular orbit of radius R at argument of latitude u, moving at angular rate
//! rate_rad_per_s (not necessarily Keplerian): r = R (cos u P + sin u Q), v = rate × r.
InertialState circular_orbit_state(double radius_m, double inclination_rad, double raan_rad, double argument_of_latitude_rad,
                                   double rate_rad_per_s);

//! Keplerian mean motion n = sqrt(mu / a^3) [rad/s] of a circular orbit of radius a.
double kepler_mean_motion(double radius_m);

//! Keplerian period 2 pi / n [s].
double kepler_period(double radius_m);

//! Right ascension of the ascending node [rad], in [0, 2 pi), of the osculating orbit (r, v).
double right_ascension_of_node(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s);

//! Argument of latitude [rad], in [0, 2 pi), of the osculating orbit (r, v).
double argument_of_latitude(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s);

}  // namespace tecs::core
