// The orbital centre and the ideal unperturbed elevator (analysis/src/orbital_centre.cpp,
// ideal_elevator.cpp) on a synthetic run whose elevator climbs the vertical with a constant
// acceleration, so that d, ḋ and d̈ are known in closed form.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tecs/analysis/ideal_elevator.hpp"
#include "tecs/analysis/orbital_centre.hpp"
#include "tecs/core/constants.hpp"

namespace tecs::analysis {
namespace {

constexpr double kAccel = 1e-3;    // the elevator's acceleration up the tether [m/s^2]
constexpr double kStart = 1000.0;  // its height above the CM at t = 0 [m]

double elevator_height(double t) { return kStart + 0.5 * kAccel * t * t; }

RunData climbing_run(bool with_scenario) {
  RunData run;
  run.source = "synthetic";
  const std::vector<std::pair<std::string, double>> bodies = {
      {"lower_platform", 10e3}, {"station", 306e3}, {"elevator", 5e3}, {"upper_platform", 10e3}};
  if (with_scenario) {
    core::Scenario sc;
    sc.orbit.altitude_m = 450e3;
    for (const auto& [name, mass] : bodies) {
      core::Body b;
      b.name = name;
      b.mass_kg = mass;
      sc.bodies.push_back(b);
    }
    run.scenario = sc;
  } else {
    run.orbital_rate_rad_per_s = 1.1e-3;
  }
  const std::size_t n = 200;
  std::vector<double> t(n), zero(n, 0.0), lower(n, 10500.0), top(n, -10000.0), elevator(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 10.0 * static_cast<double>(i);
    elevator[i] = -elevator_height(t[i]);  // CMRF z is toward the Earth
  }
  run.column_names = {"time[s]",
                      "lower_platform.cmrf_z[m]",
                      "station.cmrf_x[m]",
                      "station.cmrf_y[m]",
                      "station.cmrf_z[m]",
                      "elevator.cmrf_x[m]",
                      "elevator.cmrf_y[m]",
                      "elevator.cmrf_z[m]",
                      "upper_platform.cmrf_z[m]"};
  run.columns = {t, lower, zero, zero, zero, zero, zero, elevator, top};
  return run;
}

// Ω² = μ/R0³, R0 = Re + altitude; the orbital centre is I/(M R0) below the CM, I = Σ m z².
TEST(OrbitalCentre, IsIOverMRBelowTheCentreOfMass) {
  const RunData run = climbing_run(true);
  const double r0 = core::kEarthEquatorialRadius_m + 450e3;
  EXPECT_DOUBLE_EQ(orbital_rate(run).rad_per_s, std::sqrt(core::kEarthMu_m3_per_s2 / (r0 * r0 * r0)));
  const auto below = orbital_centre_below_cm_m(run);
  ASSERT_TRUE(below.has_value());
  const double i0 = 10e3 * 10500.0 * 10500.0 + 5e3 * kStart * kStart + 10e3 * 10000.0 * 10000.0;
  EXPECT_NEAR((*below)[0], i0 / (331e3 * r0), 1e-12);
  EXPECT_NEAR((*below)[0], 0.94, 0.01);  // the paper's chain: about 0.93 m (docs/physics.md)
}

// Central differences are exact for the quadratic d(t) = d0 + a t²/2 (interior samples, two from
// the ends for d̈), so front = 2Ω·a·t/g0 and longitudinal = (3Ω²d − a)/g0 hold to rounding, up to
// the orbital centre's own motion: I/(M R0) grows with the elevator's height, by
// 2·m_el·z·ż/(M R0) ≤ 1.3e-5 of ḋ and ≤ 3e-5 of d̈ here (z ≤ 3 km, ż ≤ 2 m/s); hence 1e-4 relative.
TEST(IdealElevator, CoriolisFrontAndGravityGradientLongitudinal) {
  const RunData run = climbing_run(true);
  const IdealElevator e = ideal_elevator(run, "station", "elevator");
  EXPECT_TRUE(e.from_orbital_centre);
  const double omega = e.omega_rad_per_s;
  const double g0 = core::kStandardGravity_m_per_s2;
  const auto below = *orbital_centre_below_cm_m(run);
  const auto& t = run.time_s();
  for (std::size_t i = 2; i + 2 < t.size(); ++i) {
    const double d = elevator_height(t[i]) + below[i];
    EXPECT_NEAR(e.distance_from_station_m[i], elevator_height(t[i]), 1e-9);
    EXPECT_DOUBLE_EQ(e.height_m[i], d);
    EXPECT_NEAR(e.speed_m_per_s[i], kAccel * t[i], 1e-4 * kAccel * t[i] + 1e-12);
    EXPECT_NEAR(e.acceleration_m_per_s2[i], kAccel, 1e-4 * kAccel);
    EXPECT_NEAR(e.front_g[i], 2.0 * omega * kAccel * t[i] / g0, 1e-4 * 2.0 * omega * kAccel * t[i] / g0 + 1e-15);
    EXPECT_DOUBLE_EQ(e.long_g[i], 3.0 * omega * omega * d / g0);
    EXPECT_NEAR(e.long_with_crawl_g[i], (3.0 * omega * omega * d - kAccel) / g0, 1e-4 * kAccel / g0);
  }
}

// Without the scenario: Ω from the run's recorded rate, and d from the centre of mass.
TEST(IdealElevator, WithoutTheScenarioMeasuresFromTheCentreOfMass) {
  const RunData run = climbing_run(false);
  EXPECT_DOUBLE_EQ(orbital_rate(run).rad_per_s, 1.1e-3);
  EXPECT_FALSE(orbital_centre_below_cm_m(run).has_value());
  const IdealElevator e = ideal_elevator(run, "station", "elevator");
  EXPECT_FALSE(e.from_orbital_centre);
  EXPECT_DOUBLE_EQ(e.height_m[0], kStart);
  RunData unknown = run;
  unknown.orbital_rate_rad_per_s.reset();
  EXPECT_THROW(orbital_rate(unknown), RunDataError);
}

}  // namespace
}  // namespace tecs::analysis
