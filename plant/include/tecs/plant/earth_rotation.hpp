#pragma once
// The Earth's rotation: the Greenwich mean sidereal angle (IAU 1982 expression, Meeus
// "Astronomical Algorithms" Eq. 12.4), and the velocity of the atmosphere turning with the
// Earth. ECI here is the frame of the mean equator and equinox of date (precession over a run
// of days is ~1e-4 deg, below the other models' accuracy).
//
//   GMST [deg] = 280.46061837 + 360.98564736629 d + 0.000387933 T^2 - T^3 / 38710000
//   d = JD(UT) - 2451545.0,  T = d / 36525
//
// The atmosphere's density depends on the Sun's hour angle at a point, H = RA(point) - RA(Sun),
// which is frame-invariant: the plant takes it from ECI directly, and the sidereal angle is
// needed only to place Earth-fixed points (a longitude) in ECI.

#include <Eigen/Core>

namespace tecs::plant {

//! Greenwich mean sidereal angle [rad] in [0, 2 pi), days_since_j2000 of UT (JD - 2451545.0).
double greenwich_mean_sidereal_angle_rad(double days_since_j2000);

//! ECI position [m] of an Earth-fixed point given by its geocentric spherical coordinates at a
//! sidereal angle: radius r, latitude, east longitude.
Eigen::Vector3d eci_from_earth_fixed(double radius_m, double latitude_rad, double longitude_rad, double sidereal_angle_rad);

//! Velocity [m/s, ECI] of the air at r when the atmosphere turns with the Earth: omega_E Z x r.
Eigen::Vector3d corotating_air_velocity(const Eigen::Vector3d& position_m);

}  // namespace tecs::plant
