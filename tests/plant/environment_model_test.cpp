// The environment at sim time t: epochs, the Sun, the atmosphere seen from ECI.
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/plant/earth_rotation.hpp"
#include "tecs/plant/environment_model.hpp"
#include "tecs/plant/epoch.hpp"
#include "tecs/plant/geodetic.hpp"
#include "test_scenarios.hpp"

namespace tecs::plant {
namespace {

using core::kDegToRad;

// A fixed Sun stays where the scenario puts it; the epoch is when the ephemeris Sun is there
// (the 2000 June solstice for 90 deg: sun_ephemeris_test).
TEST(EnvironmentModel, FixedSunLongitudeStaysPut) {
  core::Scenario sc = testing::base_scenario(1.0, 1.0, 1.0);
  sc.orbit.sun_ecliptic_longitude_rad = 90.0 * kDegToRad;
  const EnvironmentModel env(sc);
  EXPECT_TRUE(env.fixed_sun());
  for (double t : {0.0, 43200.0, 112300.0}) {
    EXPECT_NEAR(env.sun(t).direction.x(), 0.0, 1e-15);
    EXPECT_NEAR(std::asin(env.sun(t).direction.z()), env.sun(t).obliquity_rad, 1e-12);
  }
  EXPECT_NEAR(env.days_since_j2000(0.0), days_when_sun_at_longitude(90.0 * kDegToRad), 1e-12);
  EXPECT_NEAR(env.days_since_j2000(86400.0) - env.days_since_j2000(0.0), 1.0, 1e-12);
}

// With an epoch the Sun moves along the ecliptic, ~0.9856 deg a day; without either key the
// epoch is J2000.0.
TEST(EnvironmentModel, EpochSunFollowsTheEphemeris) {
  core::Scenario sc = testing::base_scenario(1.0, 1.0, 1.0);
  sc.orbit.epoch_utc = "2017-01-01T00:00:00Z";
  const EnvironmentModel env(sc);
  EXPECT_FALSE(env.fixed_sun());
  EXPECT_NEAR(env.days_since_j2000(0.0), 2457754.5 - kJulianDateJ2000, 1e-9);
  const double l0 = env.sun(0.0).ecliptic_longitude_rad;
  const double l1 = env.sun(86400.0).ecliptic_longitude_rad;
  EXPECT_NEAR((l1 - l0) / kDegToRad, 1.019, 0.002);  // early January, near perihelion: faster than the mean
  // Near perihelion the flux is (1/0.9833)^2 = 1.034 times the 1 au value.
  EXPECT_NEAR(env.solar_flux_W_per_m2(0.0) / sc.environment.solar_flux_W_per_m2, 1.034, 0.001);
  core::Scenario none = testing::base_scenario(1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(EnvironmentModel(none).days_since_j2000(0.0), 0.0);
}

// The plant's own path to the density -- an ECI position, its geodetic height and latitude, the
// Sun's hour angle from right ascensions -- gives GMAT's published density for the point placed
// at latitude 45 deg, longitude 0 with the Greenwich sidereal angle at 2017-01-01 00:00 UTC
// (jacchia_roberts_test: 1.30609e-11 kg/m^3 at 300 km for F10.7 = 100, Kp = 4). Tolerance 1 %.
TEST(EnvironmentModel, DensityFromEciPositionMatchesTheReferencePoint) {
  core::Scenario sc = testing::base_scenario(1.0, 1.0, 1.0);
  sc.orbit.epoch_utc = "2017-01-01T00:00:00Z";
  sc.environment.f107_sfu = sc.environment.f107_mean_sfu = 100.0;
  sc.environment.kp = 4.0;
  const EnvironmentModel env(sc);
  const double gmst = greenwich_mean_sidereal_angle_rad(env.days_since_j2000(0.0));
  const Eigen::Vector3d r = cartesian_from_geodetic(45.0 * kDegToRad, 0.0 + gmst, 300e3);
  const AtmosphereSample air = env.air(r, 0.0);
  EXPECT_NEAR(air.density_kg_per_m3 / 1.30609e-11, 1.0, 0.01);
}

// The shadow model is the scenario's.
TEST(EnvironmentModel, IlluminationUsesTheScenariosShadowModel) {
  core::Scenario sc = testing::base_scenario(1.0, 1.0, 1.0);
  sc.orbit.sun_ecliptic_longitude_rad = 0.0;  // +X
  const double r = core::kEarthEquatorialRadius_m + 450e3;
  const double b = std::asin(core::kEarthEquatorialRadius_m / r);
  const Eigen::Vector3d at_edge = r * Eigen::Vector3d(-std::cos(b), std::sin(b), 0.0);  // cylinder's edge: in the cones' penumbra
  sc.environment.shadow_model = ShadowModel::conical;
  EXPECT_EQ(EnvironmentModel(sc).illumination(at_edge, 0.0).region, ShadowRegion::penumbra);
  // The cylinder has no penumbra: a kilometre inside its edge is umbra, a kilometre outside is
  // sunlit (the edge's own point is either); the cones put the same two points in penumbra, 1 km
  // being well inside the penumbra, about 20 km wide there (2 x 2400 km behind the limb x the Sun's 4.65 mrad).
  const Eigen::Vector3d inside =
      r * Eigen::Vector3d(-std::cos(b), 0.0, 0.0) + Eigen::Vector3d(0.0, core::kEarthEquatorialRadius_m - 1e3, 0.0);
  const Eigen::Vector3d outside =
      r * Eigen::Vector3d(-std::cos(b), 0.0, 0.0) + Eigen::Vector3d(0.0, core::kEarthEquatorialRadius_m + 1e3, 0.0);
  sc.environment.shadow_model = ShadowModel::cylindrical;
  const EnvironmentModel cylinder(sc);
  EXPECT_NE(cylinder.illumination(at_edge, 0.0).region, ShadowRegion::penumbra);
  EXPECT_EQ(cylinder.illumination(inside, 0.0).region, ShadowRegion::umbra);
  EXPECT_EQ(cylinder.illumination(outside, 0.0).region, ShadowRegion::sunlit);
  EXPECT_DOUBLE_EQ(cylinder.illumination(inside, 0.0).fraction, 0.0);
  EXPECT_DOUBLE_EQ(cylinder.illumination(outside, 0.0).fraction, 1.0);
  sc.environment.shadow_model = ShadowModel::conical;
  EXPECT_EQ(EnvironmentModel(sc).illumination(inside, 0.0).region, ShadowRegion::penumbra);
  EXPECT_EQ(EnvironmentModel(sc).illumination(outside, 0.0).region, ShadowRegion::penumbra);
}

}  // namespace
}  // namespace tecs::plant
