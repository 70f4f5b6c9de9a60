#include "tecs/plant/radiative_heating.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "tecs/core/constants.hpp"
#include "tecs/plant/wire_view_factor.hpp"

namespace tecs::plant {

WireRadiation segment_radiation(const EnvironmentModel& env, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double t_s) {
  const Eigen::Vector3d mid = 0.5 * (lower + upper);
  const Eigen::Vector3d axis = (upper - lower).normalized();
  const double r = mid.norm();
  const Eigen::Vector3d up = mid / r;
  const Eigen::Vector3d& s = env.sun(t_s).direction;
  WireRadiation w;
  w.solar_flux_W_per_m2 = env.solar_flux_W_per_m2(t_s);
  w.sunlit_fraction = env.illumination(mid, t_s).fraction;
  w.sin_sun_to_axis = axis.cross(s).norm();
  w.cos_sun_zenith = up.dot(s);
  w.view_factor = wire_view_factor(std::asin(std::min(1.0, core::kEarthEquatorialRadius_m / r)), axis.dot(up));
  w.earth_albedo = env.settings().earth_albedo;
  w.earth_infrared_temperature_K = env.settings().earth_infrared_temperature_K;
  return w;
}

RadiativeHeating::RadiativeHeating(std::shared_ptr<const EnvironmentModel> environment, std::vector<WireThermalProperties> segments)
    : environment_(std::move(environment)), segments_(std::move(segments)) {
  if (!environment_) throw std::invalid_argument("RadiativeHeating: no environment");
}

void RadiativeHeating::temperature_rates(const HeatingContext& c, std::span<double> rates) const {
  if (rates.size() != segments_.size() || c.temperatures_K.size() != segments_.size() || c.positions_m.size() != segments_.size() + 1) {
    throw std::invalid_argument("RadiativeHeating: wrong segment count");
  }
  for (std::size_t j = 0; j < segments_.size(); ++j) {
    const WireRadiation seen = segment_radiation(*environment_, c.positions_m[j], c.positions_m[j + 1], c.time_s);
    rates[j] = wire_temperature_rate_K_per_s(segments_[j], seen, c.temperatures_K[j]);
  }
}

}  // namespace tecs::plant
