// Greenwich mean sidereal time (Meeus Eq. 12.4) and the co-rotating atmosphere.
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/core/constants.hpp"
#include "tecs/plant/earth_rotation.hpp"
#include "tecs/plant/epoch.hpp"

namespace tecs::plant {
namespace {

double hours_to_rad(double h, double m, double s) { return (h + m / 60.0 + s / 3600.0) * 15.0 * core::kDegToRad; }

// Meeus Examples 12.a and 12.b, 1987 April 10: 0h UT -> 13h10m46.3668s; 19h21m UT ->
// 8h34m57.0896s. Tolerance 1e-4 s of sidereal time (7e-9 rad): the published values have
// four decimals; double arithmetic on d ~ -4650 days is good to ~1e-10 rad.
TEST(EarthRotation, GreenwichMeanSiderealTimeOfMeeusExamples) {
  const double tol = hours_to_rad(0, 0, 1e-4);
  EXPECT_NEAR(greenwich_mean_sidereal_angle_rad(julian_date(1987, 4, 10, 0, 0, 0.0) - kJulianDateJ2000), hours_to_rad(13, 10, 46.3668),
              tol);
  EXPECT_NEAR(greenwich_mean_sidereal_angle_rad(julian_date(1987, 4, 10, 19, 21, 0.0) - kJulianDateJ2000), hours_to_rad(8, 34, 57.0896),
              tol);
}

// One sidereal day (of the WGS-84 rotation rate the drag model uses) later the angle is back:
// GMST's own rate, 360.98564736629 deg/day = 7.29211585e-5 rad/s, is the WGS-84 7.2921150e-5
// rad/s to 1.2e-7, so over a day the two part by 7.4e-7 rad; tolerance 1e-6 rad.
TEST(EarthRotation, SiderealAngleTurnsOncePerSiderealDay) {
  const double d0 = 6000.25;
  const double sidereal_day = 2.0 * core::kPi / core::kEarthRotationRate_rad_per_s / 86400.0;
  EXPECT_NEAR(std::remainder(greenwich_mean_sidereal_angle_rad(d0 + sidereal_day) - greenwich_mean_sidereal_angle_rad(d0), 2.0 * core::kPi),
              0.0, 1e-6);
}

// The air at r turns with the Earth: omega Z x r, horizontal, |v| = omega rho.
TEST(EarthRotation, CorotatingAirIsOmegaCrossR) {
  const Eigen::Vector3d r(3.0e6, 4.0e6, 5.0e6);
  const Eigen::Vector3d v = corotating_air_velocity(r);
  EXPECT_DOUBLE_EQ(v.z(), 0.0);
  EXPECT_NEAR(v.dot(r), 0.0, 1e-6);
  EXPECT_NEAR(v.norm(), core::kEarthRotationRate_rad_per_s * 5.0e6, 1e-9);
  EXPECT_GT(v.y(), 0.0);  // eastward at longitude ~53 deg: +y component for x > 0
}

}  // namespace
}  // namespace tecs::plant
