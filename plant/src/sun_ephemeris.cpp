#include "tecs/plant/sun_ephemeris.hpp"

#include <cmath>

#include "tecs/core/constants.hpp"

namespace tecs::plant {

namespace {
using core::kDegToRad;
using core::kPi;

double wrap_two_pi(double angle_rad) {
  const double a = std::fmod(angle_rad, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

//! Ecliptic longitude [rad, unwrapped] and distance [au] of the Almanac's formulas.
struct EclipticSun {
  double longitude_rad;
  double distance_au;
  double obliquity_rad;
  double longitude_rate_rad_per_day;
};

EclipticSun ecliptic_sun(double n) {
  const double mean_longitude_deg = 280.460 + 0.9856474 * n;
  const double g = (357.528 + 0.9856003 * n) * kDegToRad;
  const double lambda_deg = mean_longitude_deg + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g);
  const double rate_deg = 0.9856474 + 0.9856003 * kDegToRad * (1.915 * std::cos(g) + 0.040 * std::cos(2.0 * g));
  return {lambda_deg * kDegToRad, 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2.0 * g), (23.439 - 0.0000004 * n) * kDegToRad,
          rate_deg * kDegToRad};
}
}  // namespace

double SunPosition::declination_rad() const { return std::asin(direction.z()); }

double SunPosition::right_ascension_rad() const { return std::atan2(direction.y(), direction.x()); }

Eigen::Vector3d sun_direction_at_longitude(double ecliptic_longitude_rad, double obliquity_rad) {
  const double s = std::sin(ecliptic_longitude_rad);
  return {std::cos(ecliptic_longitude_rad), std::cos(obliquity_rad) * s, std::sin(obliquity_rad) * s};
}

SunPosition low_precision_sun(double days_since_j2000) {
  const EclipticSun e = ecliptic_sun(days_since_j2000);
  SunPosition sun;
  sun.ecliptic_longitude_rad = wrap_two_pi(e.longitude_rad);
  sun.obliquity_rad = e.obliquity_rad;
  sun.distance_m = e.distance_au * kAstronomicalUnit_m;
  sun.direction = sun_direction_at_longitude(sun.ecliptic_longitude_rad, e.obliquity_rad);
  return sun;
}

double days_when_sun_at_longitude(double ecliptic_longitude_rad) {
  constexpr double kMarchEquinox2000 = 79.3;  // days from J2000.0: 2000-03-20 ~07:35 UTC, lambda = 0
  const double target = wrap_two_pi(ecliptic_longitude_rad);
  double n = kMarchEquinox2000 + target / (2.0 * kPi) * 365.2422;
  for (int i = 0; i < 8; ++i) {  // Newton; lambda(n) is monotonic, rate 0.95..1.02 deg/day
    const EclipticSun e = ecliptic_sun(n);
    double error = std::remainder(e.longitude_rad - target, 2.0 * kPi);
    n -= error / e.longitude_rate_rad_per_day;
    if (std::abs(error) < 1e-13) break;
  }
  return n;
}

}  // namespace tecs::plant
