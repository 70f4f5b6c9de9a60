#include "tecs/plant/earth_rotation.hpp"

#include <cmath>

#include "tecs/core/constants.hpp"

namespace tecs::plant {

double greenwich_mean_sidereal_angle_rad(double days_since_j2000) {
  const double t = days_since_j2000 / 36525.0;
  // Whole turns first, so that the large daily term keeps its precision.
  const double turns = days_since_j2000 * (360.98564736629 / 360.0);
  const double deg = 280.46061837 + 360.0 * (turns - std::floor(turns)) + 0.000387933 * t * t - t * t * t / 38710000.0;
  const double rad = std::fmod(deg, 360.0) * core::kDegToRad;
  return rad < 0.0 ? rad + 2.0 * core::kPi : rad;
}

Eigen::Vector3d eci_from_earth_fixed(double radius_m, double latitude_rad, double longitude_rad, double sidereal_angle_rad) {
  const double ra = longitude_rad + sidereal_angle_rad;
  return radius_m * Eigen::Vector3d(std::cos(latitude_rad) * std::cos(ra), std::cos(latitude_rad) * std::sin(ra), std::sin(latitude_rad));
}

Eigen::Vector3d corotating_air_velocity(const Eigen::Vector3d& position_m) {
  const double w = core::kEarthRotationRate_rad_per_s;
  return Eigen::Vector3d(-w * position_m.y(), w * position_m.x(), 0.0);
}

}  // namespace tecs::plant
