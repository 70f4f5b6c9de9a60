// Radial equilibrium of the chain along the local vertical (the paper's initial state).
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/core/orbit_geometry.hpp"
#include "tecs/core/radial_equilibrium.hpp"
#include "test_scenarios.hpp"

namespace tecs::core {
namespace {

// Every body at rest in the turning frame: the sum of tension, gravity and centrifugal force
// on each is zero (solved to 1e-9 m of length, so the residual is < 1e-6 N against tensions
// of ~400 N), and the CM is at R0 (its first moment zero to 1e-9 m).
void expect_every_body_at_rest(const core::Scenario& sc, const RadialEquilibrium& eq) {
  const double r0 = core::kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  double first_moment = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    const double rho = r0 + eq.offsets_m[i];
    const double outward = sc.bodies[i].mass_kg * (eq.rate_rad_per_s * eq.rate_rad_per_s * rho - core::kEarthMu_m3_per_s2 / (rho * rho));
    const double below = i > 0 ? eq.tension_N[i - 1] : 0.0;
    const double above = i + 1 < sc.bodies.size() ? eq.tension_N[i] : 0.0;
    EXPECT_NEAR(outward - below + above, 0.0, 1e-6) << sc.bodies[i].name;
    first_moment += sc.bodies[i].mass_kg * eq.offsets_m[i];
    mass += sc.bodies[i].mass_kg;
  }
  EXPECT_NEAR(first_moment / mass, 0.0, 1e-9);
}

TEST(InitialState, PaperChainIsInRadialEquilibrium) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const RadialEquilibrium eq = solve_radial_equilibrium(sc);
  const double r0 = core::kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  expect_every_body_at_rest(sc, eq);
  for (std::size_t j = 0; j < sc.segments.size(); ++j) {
    const double ea = axial_stiffness(sc.segments[j].material);
    EXPECT_NEAR(eq.stretched_length_m[j], eq.deployed_length_m[j] * (1.0 + eq.tension_N[j] / ea), 1e-8);
    EXPECT_GT(eq.tension_N[j], 0.0);
  }
  // Hand arithmetic: the upper platform (10 t) ~10 km above the CM pulls ~3 Omega^2 d m = 376 N,
  // stretching 9 km of Kevlar (EA = 61.6 kN) by ~55 m. 2 % covers d's own stretch.
  const double n = core::kepler_mean_motion(r0);
  EXPECT_NEAR(eq.tension_N[2] / (3.0 * n * n * 10e3 * eq.offsets_m[3]), 1.0, 2e-3);
  EXPECT_NEAR(eq.stretched_length_m[2] - 9000.0, 55.0, 2.0);
}

// Stretched lengths given: the solver finds the natural lengths that give exactly them.
TEST(InitialState, StretchedLengthsAreHonoured) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.segments[1].natural_length_m.reset();
  sc.segments[1].stretched_length_m = 1000.0;
  const RadialEquilibrium eq = solve_radial_equilibrium(sc);
  EXPECT_DOUBLE_EQ(eq.stretched_length_m[1], 1000.0);
  EXPECT_LT(eq.deployed_length_m[1], 1000.0);
  EXPECT_NEAR(eq.offsets_m[2] - eq.offsets_m[1], 1000.0, 1e-9);
}

// A temperature away from the reference shortens Kevlar (CTE < 0): at 340 K the natural
// length is l0 (1 - 2e-6 * 50) = l0 - 1 m for 10 km.
TEST(InitialState, TemperatureScalesNaturalLength) {
  core::Scenario cold = testing::dumbbell(1000.0, 1000.0, 10000.0, 10.0, 10.0, 0.1);
  core::Scenario warm = cold;
  warm.initial.tether_temperature_K = 340.0;
  const auto a = solve_radial_equilibrium(cold);
  const auto b = solve_radial_equilibrium(warm);
  EXPECT_NEAR(a.stretched_length_m[0] - b.stretched_length_m[0], 1.0, 0.01);
  EXPECT_DOUBLE_EQ(b.deployed_length_m[0], 10000.0);
}

// The centre of mass placed at the Station (initial.centre_of_mass_at_station): the Station's
// offset from the CM is zero (to the solver's 1e-9 m), every body is still at rest in the
// turning frame, and only the lowest segment changed. Its change against first-order
// arithmetic: the plain solve leaves the Station delta_0 above the CM; lengthening the lower
// tether by dL raises it by dL m_0/M, so dL = -delta_0 M/m_0 in stretched length. In natural
// length: the lower platform's gradient tension T = 3 n^2 m_0 d (d its distance below the
// orbital centre, ~ the segment's length l) grows by T dL/l, stretching the segment by a
// further l (T dL/l)/EA = (T/EA) dL, so dl_n = dL (1 - T/EA)/(1 + T/EA), T/EA = 6e-3. 1e-3
// holds what this leaves out: the upper bodies' tensions change with delta_0/d ~ 1e-5.
TEST(InitialState, CentreOfMassAtTheStation) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const RadialEquilibrium plain = solve_radial_equilibrium(sc);
  sc.initial.centre_of_mass_at_station = true;
  const RadialEquilibrium eq = solve_radial_equilibrium(sc);
  EXPECT_NEAR(eq.offsets_m[1], 0.0, 1e-9);
  expect_every_body_at_rest(sc, eq);
  double mass = 0.0;
  for (const auto& b : sc.bodies) mass += b.mass_kg;
  ASSERT_GT(std::abs(plain.offsets_m[1]), 0.05) << "the stretch alone leaves the Station off the CM";
  const double stretched_change_m = -plain.offsets_m[1] * mass / sc.bodies[0].mass_kg;
  const double ea = axial_stiffness(sc.segments[0].material);
  const double strain = plain.tension_N[0] / ea;
  const double natural_change_m = stretched_change_m * (1.0 - strain) / (1.0 + strain);
  EXPECT_NEAR((eq.deployed_length_m[0] - 10500.0) / natural_change_m, 1.0, 1e-3);
  EXPECT_DOUBLE_EQ(eq.deployed_length_m[1], 1000.0);
  EXPECT_DOUBLE_EQ(eq.deployed_length_m[2], 9000.0);
  EXPECT_NEAR(eq.stretched_length_m[0], eq.deployed_length_m[0] * (1.0 + eq.tension_N[0] / ea), 1e-8);

  // Given as a stretched length, the lowest segment's stretched length is what is solved.
  sc.segments[0].natural_length_m.reset();
  sc.segments[0].stretched_length_m = 10500.0;
  const RadialEquilibrium given = solve_radial_equilibrium(sc);
  EXPECT_NEAR(given.offsets_m[1], 0.0, 1e-9);
  EXPECT_NE(given.stretched_length_m[0], 10500.0);
}

}  // namespace
}  // namespace tecs::core
