// What each segment sees (Eq. 2's inputs), from the chain's geometry and the environment.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <cmath>
#include <memory>

#include "tecs/plant/radiative_heating.hpp"
#include "tecs/plant/wire_view_factor.hpp"
#include "test_scenarios.hpp"

namespace tecs::plant {
namespace {

constexpr double kRe = core::kEarthEquatorialRadius_m;
constexpr double kR = kRe + 450e3;

EnvironmentModel sun_along_x() {
  core::Scenario sc = testing::base_scenario(1.0, 1.0, 1.0);
  sc.orbit.sun_ecliptic_longitude_rad = 0.0;  // the Sun along +X
  return EnvironmentModel(sc);
}

// A vertical segment under the Sun sees it end-on (sin beta = 0) at zenith (cos gamma = 1),
// with the vertical wire's view factor (rho - sin rho cos rho)/pi.
TEST(RadiativeHeating, VerticalSegmentUnderTheSun) {
  const EnvironmentModel env = sun_along_x();
  const WireRadiation w = segment_radiation(env, {kR - 500.0, 0, 0}, {kR + 500.0, 0, 0}, 0.0);
  EXPECT_NEAR(w.sin_sun_to_axis, 0.0, 1e-12);
  EXPECT_NEAR(w.cos_sun_zenith, 1.0, 1e-12);
  EXPECT_EQ(w.sunlit_fraction, 1.0);
  const double rho = std::asin(kRe / kR);
  EXPECT_NEAR(w.view_factor / ((rho - std::sin(rho) * std::cos(rho)) / core::kPi), 1.0, 2e-4);  // the table's error
  EXPECT_NEAR(w.solar_flux_W_per_m2, env.solar_flux_W_per_m2(0.0), 1e-12);
}

// At the terminator (dawn, 90 deg from the Sun) the vertical segment sees the Sun broadside
// and on the horizon: sin beta = 1, cos gamma = 0. Behind the Earth it is in umbra.
TEST(RadiativeHeating, SegmentAtTheTerminatorAndInEclipse) {
  const EnvironmentModel env = sun_along_x();
  const WireRadiation dawn = segment_radiation(env, {0, kR - 500.0, 0}, {0, kR + 500.0, 0}, 0.0);
  EXPECT_NEAR(dawn.sin_sun_to_axis, 1.0, 1e-12);
  EXPECT_NEAR(dawn.cos_sun_zenith, 0.0, 1e-12);
  const WireRadiation night = segment_radiation(env, {-kR + 500.0, 0, 0}, {-kR - 500.0, 0, 0}, 0.0);
  EXPECT_EQ(night.sunlit_fraction, 0.0);
  EXPECT_NEAR(night.cos_sun_zenith, -1.0, 1e-12);
}

// The heating gives each segment Eq. (2)'s rate for what it sees and its own temperature.
TEST(RadiativeHeating, RatesAreEquationTwoForEachSegment) {
  const auto env = std::make_shared<const EnvironmentModel>(sun_along_x());
  const WireThermalProperties kevlar{1e-3, 0.75, 0.5, 0.5, 12.125};
  const RadiativeHeating heating(env, {kevlar, kevlar});
  const Eigen::Vector3d p[3] = {{0, kR - 1000.0, 0}, {0, kR, 0}, {0, kR + 1000.0, 100.0}};
  const double t[2] = {250.0, 360.0};
  double rates[2] = {0.0, 0.0};
  heating.temperature_rates({0.0, p, t}, rates);
  EXPECT_GT(rates[0], 0.0);  // 250 K broadside to the Sun warms
  EXPECT_LT(rates[1], 0.0);  // 360 K is above its equilibrium (327 K from the Sun, ~340 K with the Earth IR)
  // Eq. (2) term by term, independently: the same segment at two temperatures differs only by
  // its emission, 2 pi r sigma eps (T1^4 - T2^4) / (rho c pi r^2); the absorbed terms (Sun,
  // albedo, Earth IR) cancel. Rounding of the ~1e-2 K/s rates: 1e-12 relative.
  const double t_hot[2] = {400.0, 360.0};
  double hot[2] = {0.0, 0.0};
  heating.temperature_rates({0.0, p, t_hot}, hot);
  const double emission_K_per_s = 2.0 * std::numbers::pi * kevlar.radius_m * core::kStefanBoltzmann_W_per_m2K4 * kevlar.emissivity *
                                  (std::pow(400.0, 4) - std::pow(250.0, 4)) / kevlar.heat_capacity_J_per_mK;
  EXPECT_NEAR(rates[0] - hot[0], emission_K_per_s, 1e-12 * std::abs(emission_K_per_s));
  EXPECT_NEAR(rates[1] - hot[1], 0.0, 1e-15);
  // The same wire (along y, broadside to the Sun) at the sub-solar point and behind the Earth:
  // in the shadow the Sun's term is gone, so the day side warms faster by at least the direct
  // sunlight on it, 2 r alpha I_sun / (rho c pi r^2) (and the albedo besides); the Earth IR is
  // the same at both.
  const Eigen::Vector3d day[3] = {{kR, -500.0, 0.0}, {kR, 0.0, 0.0}, {kR, 500.0, 0.0}};
  const Eigen::Vector3d shade[3] = {{-kR, -500.0, 0.0}, {-kR, 0.0, 0.0}, {-kR, 500.0, 0.0}};
  double lit[2] = {0.0, 0.0}, dark[2] = {0.0, 0.0};
  heating.temperature_rates({0.0, day, t}, lit);
  heating.temperature_rates({0.0, shade, t}, dark);
  const double sunlight_K_per_s =
      2.0 * kevlar.radius_m * kevlar.solar_absorptivity * env->solar_flux_W_per_m2(0.0) / kevlar.heat_capacity_J_per_mK;
  EXPECT_GE(lit[0] - dark[0], sunlight_K_per_s * (1 - 1e-9));
  EXPECT_LE(lit[0] - dark[0], 1.5 * sunlight_K_per_s);  // albedo 0.3 of it at most, seen from below
  EXPECT_LT(dark[0], 0.0);
}

}  // namespace
}  // namespace tecs::plant
