#include "tecs/core/orbit_geometry.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "tecs/core/constants.hpp"

namespace tecs::core {

Eigen::Matrix3d eci_from_orbital_frame(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s) {
  const Eigen::Vector3d z = -position_m.normalized();                         // to the Earth
  const Eigen::Vector3d y = velocity_m_per_s.cross(position_m).normalized();  // = -h/|h|
  const Eigen::Vector3d x = y.cross(z);                                       // along track
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  return m;
}

Eigen::Vector3d orbit_normal(double inclination_rad, double raan_rad) {
  return {std::sin(raan_rad) * std::sin(inclination_rad), -std::cos(raan_rad) * std::sin(inclination_rad), std::cos(inclination_rad)};
}

InertialState circular_orbit_state(double radius_m, double inclination_rad, double raan_rad, double argument_of_latitude_rad,
                                   double rate_rad_per_s) {
  // P toward the ascending node, Q 90 deg ahead in the orbit plane.
  const Eigen::Vector3d p(std::cos(raan_rad), std::sin(raan_rad), 0.0);
  const Eigen::Vector3d h = orbit_normal(inclination_rad, raan_rad);
  const Eigen::Vector3d q = h.cross(p);
  const double cu = std::cos(argument_of_latitude_rad);
  const double su = std::sin(argument_of_latitude_rad);
  InertialState s;
  s.position_m = radius_m * (cu * p + su * q);
  s.velocity_m_per_s = (rate_rad_per_s * h).cross(s.position_m);
  return s;
}

double kepler_mean_motion(double radius_m) { return std::sqrt(kEarthMu_m3_per_s2 / (radius_m * radius_m * radius_m)); }

double kepler_period(double radius_m) { return 2.0 * kPi / kepler_mean_motion(radius_m); }

namespace {
double wrap_two_pi(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}
}  // namespace

double right_ascension_of_node(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s) {
  const Eigen::Vector3d h = position_m.cross(velocity_m_per_s);
  // Node vector n = Z × h points to the ascending node.
  return wrap_two_pi(std::atan2(h.x(), -h.y()));
}

double argument_of_latitude(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s) {
  const Eigen::Vector3d h = position_m.cross(velocity_m_per_s);
  const Eigen::Vector3d node(-h.y(), h.x(), 0.0);
  const Eigen::Vector3d n = node.normalized();
  const Eigen::Vector3d q = h.normalized().cross(n);
  return wrap_two_pi(std::atan2(position_m.dot(q), position_m.dot(n)));
}

}  // namespace tecs::core
