#include "tecs/plant/tether_thermal.hpp"

#include <algorithm>
#include <cmath>

#include "tecs/core/constants.hpp"

namespace tecs::plant {

namespace {
using core::kPi;
using core::kStefanBoltzmann_W_per_m2K4;

double fourth(double t) { return (t * t) * (t * t); }

double absorbed_W_per_m(const WireHeatFlows& q) { return q.solar_W_per_m + q.albedo_W_per_m + q.infrared_W_per_m; }
}  // namespace

WireHeatFlows wire_heat_flows(const WireThermalProperties& w, const WireRadiation& s, double temperature_K) {
  const double r = w.radius_m;
  const double surface = 2.0 * kPi * r;  // per unit length [m]
  WireHeatFlows q;
  q.solar_W_per_m = 2.0 * r * w.solar_absorptivity * s.sunlit_fraction * s.solar_flux_W_per_m2 * s.sin_sun_to_axis;
  q.albedo_W_per_m =
      surface * s.view_factor * w.solar_absorptivity * s.earth_albedo * s.solar_flux_W_per_m2 * std::max(0.0, s.cos_sun_zenith);
  q.infrared_W_per_m =
      surface * s.view_factor * w.infrared_absorptivity * kStefanBoltzmann_W_per_m2K4 * fourth(s.earth_infrared_temperature_K);
  q.emitted_W_per_m = surface * w.emissivity * kStefanBoltzmann_W_per_m2K4 * fourth(temperature_K);
  return q;
}

double wire_temperature_rate_K_per_s(const WireThermalProperties& w, const WireRadiation& s, double temperature_K) {
  return wire_heat_flows(w, s, temperature_K).net_W_per_m() / w.heat_capacity_J_per_mK;
}

double wire_equilibrium_temperature_K(const WireThermalProperties& w, const WireRadiation& s) {
  const double absorbed = absorbed_W_per_m(wire_heat_flows(w, s, 0.0));
  return std::pow(absorbed / (2.0 * kPi * w.radius_m * w.emissivity * kStefanBoltzmann_W_per_m2K4), 0.25);
}

double wire_thermal_time_constant_s(const WireThermalProperties& w, double temperature_K) {
  const double t3 = temperature_K * temperature_K * temperature_K;
  return w.heat_capacity_J_per_mK / (8.0 * kPi * w.radius_m * w.emissivity * kStefanBoltzmann_W_per_m2K4 * t3);
}

}  // namespace tecs::plant
