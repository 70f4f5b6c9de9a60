#pragma once
// The Sun seen from the Earth's centre: the Astronomical Almanac's low-precision formulas
// (section C, "Low precision formulas for the Sun": about 0.01 deg in position between 1950
// and 2050), in the ECI frame of the mean equator and equinox of date.
//
//   n = JD - 2451545.0                             days from J2000.0
//   L = 280.460 + 0.9856474 n          [deg]       mean longitude, aberration included
//   g = 357.528 + 0.9856003 n          [deg]       mean anomaly
//   lambda = L + 1.915 sin g + 0.020 sin 2g        ecliptic longitude (latitude 0)
//   epsilon = 23.439 - 0.0000004 n     [deg]       obliquity of the ecliptic
//   R = 1.00014 - 0.01671 cos g - 0.00014 cos 2g   [au] distance
//   unit vector = (cos lambda, cos epsilon sin lambda, sin epsilon sin lambda)

#include <Eigen/Core>

namespace tecs::plant {

inline constexpr double kAstronomicalUnit_m = 1.495978707e11;                           //!< IAU 2012 [m]
inline constexpr double kSunRadius_m = 6.957e8;                                         //!< IAU 2015 nominal solar radius [m]
inline constexpr double kObliquityJ2000_rad = 23.439 * 3.14159265358979323846 / 180.0;  //!< epsilon at J2000 [rad]

struct SunPosition {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  //!< unit vector Earth -> Sun, ECI
  double distance_m = kAstronomicalUnit_m;               //!< [m]
  double ecliptic_longitude_rad = 0.0;                   //!< lambda, in [0, 2 pi) [rad]
  double obliquity_rad = kObliquityJ2000_rad;            //!< epsilon [rad]

  Eigen::Vector3d position_m() const { return distance_m * direction; }  //!< ECI [m]
  double declination_rad() const;                                        //!< asin(direction.z) [rad]
  double right_ascension_rad() const;                                    //!< atan2(y, x), in (-pi, pi] [rad]
};

//! The Astronomical Almanac's low-precision Sun at days_since_j2000 (JD - 2451545.0).
SunPosition low_precision_sun(double days_since_j2000);

//! Unit vector to a Sun at ecliptic longitude lambda (ecliptic latitude 0), obliquity epsilon.
Eigen::Vector3d sun_direction_at_longitude(double ecliptic_longitude_rad, double obliquity_rad);

//! Days from J2000.0 of the instant, in the year that starts at the March equinox of 2000
//! (n = 79.3), at which the low-precision Sun reaches ecliptic longitude lambda [rad]: the
//! default epoch of a scenario that fixes the Sun's longitude and gives no epoch.
double days_when_sun_at_longitude(double ecliptic_longitude_rad);

}  // namespace tecs::plant
