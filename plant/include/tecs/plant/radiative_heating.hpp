#pragma once
// Eq. (2) for every segment of the chain (tether_thermal.hpp), with what each segment sees
// taken at its midpoint m = (r_j + r_{j+1})/2 along its axis u:
//   - Sun: I = solar flux at the Earth's distance from the Sun (environment_model.hpp),
//     nu = the shadow model's sunlit fraction at m, sin(beta) = |u x s|;
//   - Earth: gamma the Sun's zenith angle at m (cos gamma = m.s / |m|), f the wire's view
//     factor for the Earth's half-angle asin(Re/|m|) and the angle between u and nadir;
//   - the scenario's albedo and Earth infrared temperature.

#include <memory>
#include <vector>

#include "tecs/plant/environment_model.hpp"
#include "tecs/plant/segment_heating.hpp"
#include "tecs/plant/tether_thermal.hpp"

namespace tecs::plant {

//! What one segment sees at its midpoint, and its Eq. (2) inputs.
WireRadiation segment_radiation(const EnvironmentModel& environment, const Eigen::Vector3d& lower_m, const Eigen::Vector3d& upper_m,
                                double t_s);

class RadiativeHeating final : public SegmentHeating {
 public:
  RadiativeHeating(std::shared_ptr<const EnvironmentModel> environment, std::vector<WireThermalProperties> segments);

  void temperature_rates(const HeatingContext& context, std::span<double> rates_K_per_s) const override;
  std::string name() const override { return "radiative_heating"; }
  const std::vector<WireThermalProperties>& segments() const { return segments_; }

 private:
  std::shared_ptr<const EnvironmentModel> environment_;
  std::vector<WireThermalProperties> segments_;
};

}  // namespace tecs::plant
