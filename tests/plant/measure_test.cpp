// Derived outputs: libration angles, lateral deflections, SBRF and the accelerometer model.
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/core/orbit_geometry.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

// The accelerometer of a body at distance d above the orbital centre reads the gravity
// gradient, 3 Omega^2 d, along the chain toward the Earth (its tethers pull it down).
// For the elevator (d ~ 1007 m) the tolerance is 2e-3: the orbital centre lies
// I/(M R0) = 0.93 m below the CM (9e-4 of d) and second-order terms are O(d/R0) = 1.5e-4.
// The reading comes from the tension forces, not from differentiated positions.
TEST(Measure, SpecificForceAlongTheVerticalIsThreeOmegaSquaredD) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  Plant p(sc);
  const Measurements m = p.measure();
  const double n = core::kepler_mean_motion(core::kEarthEquatorialRadius_m + sc.orbit.altitude_m);
  const double d = -m.bodies[2].position_cmrf_m.z();  // CMRF z points to the Earth
  ASSERT_GT(d, 1000.0);
  const Eigen::Vector3d sf = m.bodies[2].specific_force_sbrf_m_per_s2;
  EXPECT_NEAR(sf.z() / (3.0 * n * n * d), 1.0, 2e-3);
  EXPECT_NEAR(sf.x(), 0.0, 1e-12);
  EXPECT_NEAR(sf.y(), 0.0, 1e-12);
  // The same number straight from the tensions on the elevator.
  EXPECT_NEAR(sf.z(), (m.segments[1].tension_N - m.segments[2].tension_N) / 5e3, 1e-12);
  // In g: the paper's elevator DC is 3.86e-4 g (Fig. 5c). Ours within 1 %.
  EXPECT_NEAR(sf.z() / core::kStandardGravity_m_per_s2 / 3.86e-4, 1.0, 0.01);
}

// The Station's longitudinal DC with the CM at the Station (the paper's configuration). In the
// chain's radial equilibrium every body turns at one rate w about the Earth; the Station's
// accelerometer reads w^2 R0 - mu/R0^2 (its tethers supply the difference). The bodies at
// heights x_i above the CM (R0 + x_i, sum m_i x_i = 0) balance gravity and centrifugal force
// in sum: w^2 sum m_i (R0 + x_i) = sum m_i mu/(R0 + x_i)^2. Expanding 1/(1+u)^2 = 1 - 2u + 3u^2
// with u = x/R0, the first-order terms vanish with sum m x = 0:
//   w^2 = n^2 (1 + 3 I/(M R0^2)),   I = sum m_i x_i^2,  n^2 = mu/R0^3,
// so the Station at the CM reads  w^2 R0 - n^2 R0 = 3 n^2 I/(M R0): the gravity gradient at a
// point I/(M R0) = 0.93 m above the orbital centre (the zero-acceleration point). The next
// term, -4 n^2 sum m x^3/(M R0^2), is 1e-3 of it (x/R0 = 1.5e-3). 2 %, the tolerance,
// holds it and the paper's 3.6e-7 g (Fig. 4c; this closed form gives 3.57e-7 g).
// 3 n^2 (I/(M R0) + h): the Station's expected longitudinal reading at height h above the CM.
double station_gradient_reading(const core::Scenario& sc, const Measurements& m) {
  const double r0 = core::kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  const double n = core::kepler_mean_motion(r0);
  double inertia = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    inertia += sc.bodies[i].mass_kg * m.bodies[i].position_cmrf_m.squaredNorm();
    mass += sc.bodies[i].mass_kg;
  }
  const double station_height_m = -m.bodies[1].position_cmrf_m.z();  // CMRF z points to the Earth
  return 3.0 * n * n * (inertia / (mass * r0) + station_height_m);
}

TEST(Measure, StationDcIsTheOrbitalCentreOffsetWithTheCmAtTheStation) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.initial.centre_of_mass_at_station = true;
  Plant p(sc);
  const Measurements m = p.measure();
  EXPECT_NEAR(m.bodies[1].position_cmrf_m.norm(), 0.0, 1e-6);
  const double expected = station_gradient_reading(sc, m);
  const double sf = m.bodies[1].specific_force_sbrf_m_per_s2.z();
  EXPECT_NEAR(sf / expected, 1.0, 0.02);
  EXPECT_NEAR(sf / core::kStandardGravity_m_per_s2 / 3.6e-7, 1.0, 0.02);
}

// Without the CM placed, the stretch leaves the Station ~0.1 m above the CM and its DC adds
// that height's gradient: 3 n^2 (I/(M R0) + h), 2 % again (same expansion).
TEST(Measure, StationDcAddsTheGradientOfItsHeightAboveTheCm) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  Plant p(sc);
  const Measurements m = p.measure();
  ASSERT_GT(std::abs(m.bodies[1].position_cmrf_m.z()), 0.05);
  EXPECT_NEAR(m.bodies[1].specific_force_sbrf_m_per_s2.z() / station_gradient_reading(sc, m), 1.0, 0.02);
}

// Libration angles and lateral deflections of a configuration built by hand: the chain tilted
// by theta = 3 deg, phi = 2 deg is measured as such (to 1e-9 rad: rounding of 1e-9 m in
// 2e4 m), and displacing the elevator 2 m along SBRF x and 1 m along SBRF y shows as
// epsilon_I = 2 m, epsilon_O = 1 m.
TEST(Measure, LibrationAnglesAndLateralDeflections) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.initial.libration_in_plane_rad = 3.0 * core::kDegToRad;
  sc.initial.libration_out_of_plane_rad = 2.0 * core::kDegToRad;
  Plant p(sc);
  Measurements m = p.measure();
  EXPECT_NEAR(m.geometry.libration_in_plane_rad, 3.0 * core::kDegToRad, 1e-9);
  EXPECT_NEAR(m.geometry.libration_out_of_plane_rad, 2.0 * core::kDegToRad, 1e-9);
  EXPECT_NEAR(m.geometry.lateral_in_plane_m[2], 0.0, 1e-8);

  Eigen::VectorXd x = p.state();
  const Eigen::Matrix3d eci_from_sbrf = m.eci_from_cmrf * m.geometry.orbital_from_sbrf;
  x.segment<3>(6) += eci_from_sbrf * Eigen::Vector3d(2.0, 1.0, 0.0);
  p.set_state(x);
  m = p.measure();
  EXPECT_NEAR(m.geometry.lateral_in_plane_m[2], 2.0, 1e-6);
  EXPECT_NEAR(m.geometry.lateral_out_of_plane_m[2], 1.0, 1e-6);
  EXPECT_EQ(m.geometry.lateral_in_plane_m[0], 0.0);
  EXPECT_EQ(m.geometry.lateral_in_plane_m[3], 0.0);
}

}  // namespace
}  // namespace tecs::plant
