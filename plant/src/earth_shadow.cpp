#include "tecs/plant/earth_shadow.hpp"

#include <algorithm>
#include <cmath>

#include "tecs/core/constants.hpp"
#include "tecs/plant/sun_ephemeris.hpp"

namespace tecs::plant {

namespace {
constexpr double kRe = core::kEarthEquatorialRadius_m;

//! Apparent radii of the Sun (a) and the Earth (b), and the separation of their centres (c) [rad].
struct Discs {
  double a, b, c;
};

Discs discs(const Eigen::Vector3d& r, const Eigen::Vector3d& sun) {
  const Eigen::Vector3d to_sun = sun - r;
  const double d_sun = to_sun.norm(), d_earth = r.norm();
  const double cos_c = std::clamp(-r.dot(to_sun) / (d_earth * d_sun), -1.0, 1.0);
  return {std::asin(kSunRadius_m / d_sun), std::asin(std::min(1.0, kRe / d_earth)), std::acos(cos_c)};
}

//! Distance [m] of r outside the cylindrical shadow's surface (negative inside).
double cylinder_margin(const Eigen::Vector3d& r, const Eigen::Vector3d& sun) {
  const Eigen::Vector3d s = sun.normalized();
  const double along = r.dot(s);
  if (along >= 0.0) return r.norm() - kRe;  // sunward half: continuous with the axis distance at along = 0
  return (r - along * s).norm() - kRe;
}
}  // namespace

ShadowMargins shadow_margins(ShadowModel model, const Eigen::Vector3d& r, const Eigen::Vector3d& sun) {
  if (model == ShadowModel::cylindrical) {
    const double m = cylinder_margin(r, sun);
    return {m, m};
  }
  const Discs d = discs(r, sun);
  return {d.c - (d.a + d.b), d.c - (d.b - d.a)};
}

Illumination illumination(ShadowModel model, const Eigen::Vector3d& r, const Eigen::Vector3d& sun) {
  if (model == ShadowModel::cylindrical) {
    if (cylinder_margin(r, sun) < 0.0) return {0.0, ShadowRegion::umbra};
    return {1.0, ShadowRegion::sunlit};
  }
  const auto [a, b, c] = discs(r, sun);
  if (c >= a + b) return {1.0, ShadowRegion::sunlit};
  if (c <= b - a) return {0.0, ShadowRegion::umbra};
  if (c <= a - b) return {1.0 - (b * b) / (a * a), ShadowRegion::penumbra};  // annular (a far point)
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double overlap = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) + b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return {std::clamp(1.0 - overlap / (core::kPi * a * a), 0.0, 1.0), ShadowRegion::penumbra};
}

}  // namespace tecs::plant
