// The Station's lateral damper (controllers/station_lateral_damper.hpp): its mode frequency
// against independent solutions of the three-mass chain, and the law's signs, gain and reach.
// That it damps the plant's mode is tests/loop/closed_loop_damping_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "sensor_frames.hpp"
#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/controllers/coriolis_damper.hpp"
#include "tecs/controllers/station_lateral_damper.hpp"
#include "test_scenarios.hpp"

namespace tecs::controllers {
namespace {

// Symmetric ends (m on springs k either side of M): the mode with both ends moving together
// against M solves m x'' = -k (x - X), M X'' = -2 k (X - x), so w^2 = (k/m)(1 + 2 m/M) exactly;
// the other root is the ends against each other, w^2 = k/m.
TEST(StationLateralDamper, SymmetricEndsGiveTheClosedForm) {
  const double m = 10e3, between = 311e3, k = 0.0376;
  EXPECT_NEAR(station_lateral_frequency_rad_per_s(m, between, m, k, k), std::sqrt(k / m * (1.0 + 2.0 * m / between)), 1e-15);
}

// Unequal ends: the larger eigenvalue of K x = w^2 M x for the free chain (springs between
// the ends and the middle), from Eigen's generalised symmetric solver.
TEST(StationLateralDamper, UnequalEndsMatchTheEigenvaluesOfTheChain) {
  const double m_low = 10e3, between = 311e3, m_up = 7e3, k_low = 0.0376, k_up = 0.051;
  Eigen::Matrix3d stiffness;
  stiffness << k_low, -k_low, 0.0, -k_low, k_low + k_up, -k_up, 0.0, -k_up, k_up;
  const Eigen::Matrix3d mass = Eigen::Vector3d(m_low, between, m_up).asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> solver(stiffness, mass);
  const double w_eigen = std::sqrt(solver.eigenvalues().maxCoeff());
  EXPECT_NEAR(station_lateral_frequency_rad_per_s(m_low, between, m_up, k_low, k_up) / w_eigen, 1.0, 1e-12);
}

// The paper's chain at its radial equilibrium: the ends librate alone at sqrt(3) Omega (their
// gravity-gradient tension T = 3 Omega^2 m L, to the few per mille the Station's offset from
// the orbital centre and the elevator's pull add), so the mode is sqrt(3 (1 + 20/311)) Omega =
// 1.787 Omega, within 1 %.
TEST(StationLateralDamper, ThePapersChainRingsAtAbout1Point79Omega) {
  const core::Scenario sc = testing::paper_chain(100.0, 10.0, 0.1);
  const ChainParameters chain = chain_parameters(sc);
  StationLateralDamping d;
  size_station_lateral_damping(d, chain);
  ASSERT_TRUE(d.applies);
  EXPECT_EQ(d.lower_tether, 0u);
  EXPECT_EQ(d.upper_tether, 1u);
  const core::SensorFrame f = testing::equilibrium_frame(sc);
  station_lateral_damping(f, chain, 0.3, d);
  EXPECT_NEAR(d.frequency_rad_per_s / f.orbit_rate_rad_per_s, std::sqrt(3.0 * (1.0 + 20e3 / 311e3)), 0.01 * 1.787);
  EXPECT_NEAR(d.gain, 0.3 * d.frequency_rad_per_s / f.orbit_rate_rad_per_s, 1e-12);
}

// The Station 0.5 m ahead of the end-to-end line and moving ahead at 2 mm/s (the rest at
// rest): epsilon = 0.5 m, epsilon' = 2e-3 m/s; the lower tether gets +kappa epsilon' and the
// upper -kappa epsilon', and the offsets +-kappa epsilon.
TEST(StationLateralDamper, LowerTetherFollowsTheStationsDeflectionRateAndUpperOpposes) {
  const core::Scenario sc = testing::paper_chain(100.0, 10.0, 0.1);
  const ChainParameters chain = chain_parameters(sc);
  core::SensorFrame f = testing::equilibrium_frame(sc);
  f.bodies[1].position_m.x() += 0.5;
  f.bodies[1].velocity_m_per_s.x() = 2e-3;
  StationLateralDamping d;
  size_station_lateral_damping(d, chain);
  station_lateral_damping(f, chain, 0.3, d);
  EXPECT_NEAR(d.lateral_m, 0.5, 1e-9);
  EXPECT_NEAR(d.lateral_rate_m_per_s, 2e-3, 1e-9);
  EXPECT_NEAR(d.lower_rate_m_per_s, d.gain * 2e-3, 1e-12);
  EXPECT_NEAR(d.upper_rate_m_per_s, -d.gain * 2e-3, 1e-12);
  EXPECT_NEAR(d.lower_offset_m, d.gain * 0.5, 1e-9);
  EXPECT_NEAR(d.upper_offset_m, -d.gain * 0.5, 1e-9);
}

// The servo of the accumulated offsets: a reel that has accumulated nothing while the law's
// offset is kappa epsilon gets (kappa epsilon - 0)/kOffsetServo_s on top, and what it then
// accumulates is that rate times the period.
TEST(StationLateralDamper, ServoPullsWhatTheReelsAccumulatedOntoTheOffsets) {
  const core::Scenario sc = testing::paper_chain(100.0, 10.0, 0.1);
  const ChainParameters chain = chain_parameters(sc);
  core::SensorFrame f = testing::equilibrium_frame(sc);
  f.bodies[1].position_m.x() += 0.5;
  StationLateralDamping d;
  size_station_lateral_damping(d, chain);
  StationLateralDamper damper;
  damper.update(f, chain, 0.3, 0.1, d);
  EXPECT_NEAR(d.lower_rate_m_per_s, d.gain * 0.5 / CoriolisDamper::kOffsetServo_s, 1e-12);
  EXPECT_NEAR(d.upper_rate_m_per_s, -d.gain * 0.5 / CoriolisDamper::kOffsetServo_s, 1e-12);
  damper.update(f, chain, 0.3, 0.1, d);
  const double accumulated = 0.1 * d.gain * 0.5 / CoriolisDamper::kOffsetServo_s;
  EXPECT_NEAR(d.lower_rate_m_per_s, (d.gain * 0.5 - accumulated) / CoriolisDamper::kOffsetServo_s, 1e-12);
}

// Nothing to act on: the Station at an end of the chain, or one of its tethers without a reel.
TEST(StationLateralDamper, AppliesOnlyBetweenTwoReeledTethers) {
  core::Scenario sc = testing::paper_chain(100.0, 10.0, 0.1);
  sc.segments[2].reel.reset();
  StationLateralDamping d;
  size_station_lateral_damping(d, chain_parameters(sc));
  EXPECT_FALSE(d.applies);
  const core::Scenario two = testing::dumbbell(306e3, 10e3, 10000.0, 100.0, 10.0, 0.1);
  size_station_lateral_damping(d, chain_parameters(two));
  EXPECT_FALSE(d.applies);
  core::SensorFrame f = testing::equilibrium_frame(two);
  station_lateral_damping(f, chain_parameters(two), 0.3, d);
  EXPECT_EQ(d.lower_rate_m_per_s, 0.0);
  EXPECT_EQ(d.upper_rate_m_per_s, 0.0);
}

}  // namespace
}  // namespace tecs::controllers
