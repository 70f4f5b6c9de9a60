// The centre-of-mass hold (controllers/centre_of_mass_hold.hpp): what it measures, the rate it
// asks of the lowest reel, and the time constants it refuses.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sensor_frames.hpp"
#include "tecs/controllers/centre_of_mass_hold.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/radial_equilibrium.hpp"
#include "test_scenarios.hpp"

namespace tecs::controllers {
namespace {

constexpr std::int64_t kPeriod_ns = 100'000'000;

// Three bodies of 1, 2 and 1 kg at heights -1, 0 and +3 m (the Station, 2 kg, at 0): the CM is
// at (−1 + 0 + 3)/4 = 0.5 m, so the Station is 0.5 m below it, whichever way the chain points.
TEST(CentreOfMassHold, MeasuresTheStationsHeightAboveTheCmAlongTheChain) {
  ChainParameters chain;
  chain.masses_kg = {1.0, 2.0, 1.0};
  chain.axial_stiffness_N = {1.0, 1.0};
  chain.reference_body = 1;
  core::SensorFrame f;
  f.bodies.resize(3);
  const Eigen::Vector3d up(0.0, 0.0, -1.0);  // z points to the Earth
  f.bodies[0].position_m = -1.0 * up;
  f.bodies[2].position_m = 3.0 * up;
  EXPECT_NEAR(station_height_above_centre_of_mass(f, chain), -0.5, 1e-15);
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())).toRotationMatrix();
  for (auto& b : f.bodies) b.position_m = tilt * b.position_m;
  EXPECT_NEAR(station_height_above_centre_of_mass(f, chain), -0.5, 1e-15);
}

// The paper's chain with the lower tether 30 m too long: the Station sits 30 m x 10/331 = 0.9 m
// above the CM (plus the stretch's ~0.1 m). The hold hauls in at delta/(s tau): with
// s = (m_0/M)(1 + eps)/(1 - eps) from the load cell's tension, computed here by hand.
TEST(CentreOfMassHold, HaulsInWhenTheStationIsAboveTheCm) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  *sc.segments[0].natural_length_m += 30.0;
  sc.control.centre_of_mass_hold = true;
  sc.control.centre_of_mass_time_constant_s = 1e4;
  const ChainParameters chain = chain_parameters(sc);
  const core::SensorFrame f = testing::equilibrium_frame(sc);
  const double delta = station_height_above_centre_of_mass(f, chain);
  EXPECT_NEAR(delta, 30.0 * 10e3 / 331e3, 0.15);
  const CentreOfMassHold hold(sc, chain);
  ASSERT_TRUE(hold.enabled());
  const double eps = f.segments[0].tension_N / core::axial_stiffness(sc.segments[0].material);
  const double s = (10e3 / 331e3) * (1.0 + eps) / (1.0 - eps);
  EXPECT_NEAR(hold.rate_m_per_s(f, chain), -delta / (s * 1e4), 1e-15);
  EXPECT_LT(hold.rate_m_per_s(f, chain), 0.0);

  // Through the reel controller: only the lowest reel's command changes, by that rate.
  auto with = make_reel_controller("paper");
  auto without = make_reel_controller("paper");
  with->configure(sc);
  sc.control.centre_of_mass_hold = false;
  without->configure(sc);
  core::ActuatorCommand a, b;
  with->activate(f);
  without->activate(f);
  with->update(0, kPeriod_ns, f, nullptr, a);
  without->update(0, kPeriod_ns, f, nullptr, b);
  EXPECT_NEAR(a.reel_rate_m_per_s[0] - b.reel_rate_m_per_s[0], hold.rate_m_per_s(f, chain), 1e-15);
  EXPECT_EQ(a.reel_rate_m_per_s[1], b.reel_rate_m_per_s[1]);
  EXPECT_EQ(a.reel_rate_m_per_s[2], b.reel_rate_m_per_s[2]);
  EXPECT_EQ(a.crawler_rate_m_per_s, b.crawler_rate_m_per_s);
}

// A loop fast enough to spoil the lower tether's damping is refused, naming the key and the
// shortest time constant allowed: 1/(2 w tau) <= 0.01 with w = 0.0246 rad/s gives 2030 s.
TEST(CentreOfMassHold, RefusesATimeConstantThatWouldSpoilTheDamping) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.control.centre_of_mass_hold = true;
  sc.control.centre_of_mass_time_constant_s = 1000.0;
  const ChainParameters chain = chain_parameters(sc);
  try {
    CentreOfMassHold hold(sc, chain);
    FAIL() << "a 1000 s hold was accepted";
  } catch (const ControlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("control.centre_of_mass_time_constant_s"), std::string::npos) << what;
    EXPECT_NE(what.find("lower_tether"), std::string::npos) << what;
    EXPECT_NE(what.find("at least 20"), std::string::npos) << what;
  }
  sc.control.centre_of_mass_time_constant_s = 2100.0;
  EXPECT_NO_THROW(CentreOfMassHold(sc, chain));
  sc.segments[0].reel.reset();
  EXPECT_THROW(CentreOfMassHold(sc, chain_parameters(sc)), ControlError);
}

}  // namespace
}  // namespace tecs::controllers
