// The Jacchia-Roberts atmosphere against published GMAT output, and its trends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tecs/core/constants.hpp"
#include "tecs/plant/earth_rotation.hpp"
#include "tecs/plant/epoch.hpp"
#include "tecs/plant/jacchia_roberts.hpp"
#include "tecs/plant/sun_ephemeris.hpp"

namespace tecs::plant {
namespace {

using core::kDegToRad;

//! The point at geodetic latitude/longitude and height, at a UTC Julian date: the Sun from the
//! Almanac's low-precision formulas, its hour angle from the Greenwich sidereal angle.
AtmospherePoint point_at(double jd, double latitude_deg, double longitude_deg, double height_km) {
  const double days = jd - kJulianDateJ2000;
  const SunPosition sun = low_precision_sun(days);
  AtmospherePoint p;
  p.height_m = height_km * 1e3;
  p.latitude_rad = latitude_deg * kDegToRad;
  p.sun_hour_angle_rad = greenwich_mean_sidereal_angle_rad(days) + longitude_deg * kDegToRad - sun.right_ascension_rad();
  p.sun_declination_rad = sun.declination_rad();
  return p;
}

struct Reference {
  double kp;
  double height_km;
  double density_kg_m3;
};

// GMAT R2018a's JacchiaRoberts, 2017-01-01 00:00:00 UTC, latitude 45 deg, longitude 0 deg,
// F10.7 = 81-day mean = 100 (the values published with SatelliteToolbox.jl's jr1971 tests,
// there in g/cm^3). Tolerance 1 %: the model's inputs here (the Sun to 0.01 deg, so the hour
// angle and declination, GMST) differ from GMAT's by far less than moves the density by 1e-4;
// what differs is arithmetic order and GMAT's own Sun (DE ephemeris, TOD frame).
class GmatReference : public ::testing::TestWithParam<Reference> {};

TEST_P(GmatReference, DensityWithinOnePercent) {
  const Reference r = GetParam();
  const double jd = julian_date(2017, 1, 1, 0, 0, 0.0);
  const JacchiaRoberts model(SpaceWeather{100.0, 100.0, r.kp});
  const double rho = model.density_kg_per_m3(point_at(jd, 45.0, 0.0, r.height_km), atmosphere_date(jd - kJulianDate1958));
  const double error_percent = 100.0 * (rho / r.density_kg_m3 - 1.0);
  RecordProperty("density_kg_m3", std::to_string(rho));
  RecordProperty("error_percent", std::to_string(error_percent));
  std::printf("Kp %g, %g km: %.6g kg/m^3 (GMAT %.6g), error %+.4f %%\n", r.kp, r.height_km, rho, r.density_kg_m3, error_percent);
  EXPECT_NEAR(error_percent, 0.0, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Kp149, GmatReference,
                         ::testing::Values(Reference{1, 300, 9.08858e-12}, Reference{1, 700, 8.51674e-15}, Reference{4, 300, 1.30609e-11},
                                           Reference{4, 700, 1.34785e-14}, Reference{9, 300, 3.52129e-11}, Reference{9, 700, 1.28622e-13}));

// The same GMAT run at the other published heights: both sides of 125 km (the inflection
// point, where Roberts' fits of the constituents at 125 km take over), the 100-125 km
// diffusion region (Roberts' closed-form integral from his fit of rho(100 km)), and 1500 km
// (hydrogen counts above 500 km).
INSTANTIATE_TEST_SUITE_P(OtherHeights, GmatReference,
                         ::testing::Values(Reference{4, 100.1, 6.8354e-7}, Reference{4, 110.5, 1.2124e-7}, Reference{4, 125, 1.60849e-8},
                                           Reference{4, 125.1, 1.58997e-8}, Reference{4, 1500, 4.00464e-16},
                                           Reference{1, 100.1, 6.28941e-7}, Reference{1, 110.5, 1.11456e-7},
                                           Reference{1, 1500, 2.86915e-16}, Reference{9, 100.1, 9.75634e-7},
                                           Reference{9, 110.5, 1.73699e-7}, Reference{9, 1500, 1.97775e-15}));

// GMAT's published values at 92 and 100 km (3.88e-6 and 3.97e-6 kg/m^3 for Kp 4) are not
// matched: they rise above the 90 km boundary value (3.46e-6 x corrections) and drop by a
// factor 5.8 between 100 and 100.1 km, which no barometric profile does. This model integrates
// the mixed region from Jacchia's 90 km boundary and reaches 100 km at Roberts' independent
// fit of rho(100 km) -- a check of the analytic integration: 0.5 % covers the 0.1 km step
// between the two sides (scale height ~6 km: 1.7 % per 0.1 km, taken out by the log-linear
// extrapolation below) and the fit's own error.
TEST(JacchiaRoberts, MixedRegionMeetsRobertsFitAt100km) {
  const double jd = julian_date(2017, 1, 1, 0, 0, 0.0);
  const AtmosphereDate date = atmosphere_date(jd - kJulianDate1958);
  for (double kp : {1.0, 4.0, 9.0}) {
    const JacchiaRoberts model(SpaceWeather{100.0, 100.0, kp});
    const double below = model.density_kg_per_m3(point_at(jd, 45.0, 0.0, 100.0), date);
    const double above1 = model.density_kg_per_m3(point_at(jd, 45.0, 0.0, 100.1), date);
    const double above2 = model.density_kg_per_m3(point_at(jd, 45.0, 0.0, 100.2), date);
    const double extrapolated = above1 * above1 / above2;  // log-linear back to 100.0 km
    EXPECT_NEAR(below / extrapolated, 1.0, 5e-3) << "Kp " << kp;
  }
}

// Density falls with height everywhere from the 90 km floor to the 2500 km top (each step
// 1 km below 200 km, 10 km above), and is 0 above the top.
TEST(JacchiaRoberts, DensityFallsWithHeight) {
  const double jd = julian_date(2017, 1, 1, 0, 0, 0.0);
  const AtmosphereDate date = atmosphere_date(jd - kJulianDate1958);
  const JacchiaRoberts model(SpaceWeather{150.0, 150.0, 3.0});
  double previous = model.density_kg_per_m3(point_at(jd, 20.0, 30.0, 90.0), date);
  for (double h = 91.0; h <= 2500.0; h += h < 200.0 ? 1.0 : 10.0) {
    const double rho = model.density_kg_per_m3(point_at(jd, 20.0, 30.0, h), date);
    ASSERT_LT(rho, previous) << h << " km";
    previous = rho;
  }
  EXPECT_EQ(model.density_kg_per_m3(point_at(jd, 20.0, 30.0, 2600.0), date), 0.0);
  EXPECT_THROW(model.density_kg_per_m3(point_at(jd, 20.0, 30.0, 89.0), date), std::domain_error);
}

// Solar and geomagnetic activity heat the thermosphere and raise the density at every height.
TEST(JacchiaRoberts, DensityRisesWithF107AndKp) {
  const double jd = julian_date(2017, 1, 1, 0, 0, 0.0);
  const AtmosphereDate date = atmosphere_date(jd - kJulianDate1958);
  for (double h : {150.0, 300.0, 450.0, 700.0}) {
    const AtmospherePoint p = point_at(jd, 28.5, 0.0, h);
    double previous = 0.0;
    for (double f : {70.0, 100.0, 150.0, 200.0, 250.0}) {
      const double rho = JacchiaRoberts(SpaceWeather{f, f, 3.0}).density_kg_per_m3(p, date);
      EXPECT_GT(rho, previous) << h << " km, F10.7 " << f;
      previous = rho;
    }
    previous = 0.0;
    for (double kp : {0.0, 1.0, 3.0, 5.0, 7.0, 9.0}) {
      const double rho = JacchiaRoberts(SpaceWeather{150.0, 150.0, kp}).density_kg_per_m3(p, date);
      EXPECT_GT(rho, previous) << h << " km, Kp " << kp;
      previous = rho;
    }
  }
}

// The diurnal bulge: T_inf peaks in the afternoon (tau = 0 at H = 37 - 6 sin(80) deg ~ 31
// deg, about 14:00 local time) and is lowest after midnight. With the Sun on the equator
// at the point's latitude 0: day T_c (1 + 0.3 cos^2.2(0)) = 1.3 T_c, night T_c (1 + 0.3 sin^2.2 0) = T_c.
TEST(JacchiaRoberts, ExosphericTemperatureHasTheDiurnalBulge) {
  const JacchiaRoberts model(SpaceWeather{150.0, 150.0, 0.0});
  const double tc = 379.0 + 3.24 * 150.0;
  AtmospherePoint p;
  p.height_m = 450e3;
  p.sun_hour_angle_rad = (37.0 - 6.0 * std::sin(80.0 * kDegToRad)) * kDegToRad;
  const double kp_term = 0.03;  // 28 Kp + 0.03 e^Kp at Kp = 0
  EXPECT_NEAR(model.exospheric_temperature_K(p), 1.3 * tc + kp_term, 0.05);
  p.sun_hour_angle_rad += core::kPi;  // tau = +-pi: cos(tau/2) = 0
  EXPECT_NEAR(model.exospheric_temperature_K(p), tc + kp_term, 1.0);
}

}  // namespace
}  // namespace tecs::plant
