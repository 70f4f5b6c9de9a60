// The plant's side of the node contract: its sensors read off its measurements, and the one
// actuator command of a tick taken as it is.
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/plant/plant.hpp"
#include "tecs/plant/sensor_actuator_mapping.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

TEST(SensorActuatorMapping, SensorsAreThePlantsMeasurementsRelativeToTheStation) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.initial.libration_in_plane_rad = 0.01;
  Plant p(sc);
  const Measurements m = p.measure();
  const core::SensorFrame f = sense(m, 1);
  ASSERT_EQ(f.segments.size(), 3u);
  ASSERT_EQ(f.bodies.size(), 4u);
  EXPECT_EQ(f.segments[2].tension_N, m.segments[2].tension_N);
  EXPECT_EQ(f.segments[0].deployed_length_m, m.segments[0].deployed_length_m);
  EXPECT_EQ(f.segments[1].measured_length_m, m.segments[1].length_m);
  EXPECT_EQ(f.segments[1].reel_rate_m_per_s, m.segments[1].reel_rate_m_per_s);
  EXPECT_EQ(f.segments[0].temperature_K, m.segments[0].temperature_K);
  EXPECT_EQ(f.bodies[1].position_m.norm(), 0.0);
  EXPECT_NEAR((f.bodies[3].position_m - (m.bodies[3].position_cmrf_m - m.bodies[1].position_cmrf_m)).norm(), 0.0, 1e-12);
  // The orbit rate |r x v| / r^2 of the CM: on the initial circular orbit, the equilibrium's
  // rate to rounding (1e-12 rad/s of 1.1e-3).
  EXPECT_NEAR(f.orbit_rate_rad_per_s, p.initial_equilibrium().rate_rad_per_s, 1e-12);
  EXPECT_EQ(f.tick, 0);
  EXPECT_EQ(f.time_ns, 0);
}

TEST(SensorActuatorMapping, SensingIntoAFrameKeepsItsStorage) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  Plant p(sc);
  core::SensorFrame f;
  sense(p.measure(), 1, f);
  const auto* segments = f.segments.data();
  const auto* bodies = f.bodies.data();
  p.step();
  sense(p.measure(), 1, f);
  EXPECT_EQ(f.segments.data(), segments);
  EXPECT_EQ(f.bodies.data(), bodies);
  EXPECT_EQ(f.tick, 1);
}

TEST(SensorActuatorMapping, TheCommandIsAppliedAsItIs) {
  core::ActuatorCommand c;
  c.tick = 7;
  c.reel_rate_m_per_s = {0.1, 0.0, -0.2};
  c.crawler_rate_m_per_s = 0.65;
  const ActuatorCommands a = actuator_commands(c);
  EXPECT_EQ(a.reel_rate_m_per_s, c.reel_rate_m_per_s);
  EXPECT_EQ(a.crawler_rate_m_per_s, 0.65);
}

// A command that does not fit the chain is refused, naming the tick and the field, and never
// applied: the wrong number of rates, a rate that is not finite, a rate on a segment with no
// reel (the paper's Station-elevator segment), a crawler rate on a chain without a crawler.
TEST(SensorActuatorMapping, ACommandThatDoesNotFitIsRefusedNamingTheField) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  core::ActuatorCommand c;
  c.tick = 12;
  c.reel_rate_m_per_s = {0.1, 0.0, -0.2};
  c.crawler_rate_m_per_s = 0.5;
  std::string why;
  EXPECT_TRUE(command_fits(c, sc, &why));
  EXPECT_TRUE(why.empty());
  auto refused = [&](const core::ActuatorCommand& bad, const std::string& words) {
    std::string w;
    EXPECT_FALSE(command_fits(bad, sc, &w));
    EXPECT_NE(w.find(words), std::string::npos) << w;
  };
  core::ActuatorCommand bad = c;
  bad.reel_rate_m_per_s.pop_back();
  refused(bad, "tick 12: tecs/ActuatorCommand has 2 reel rates; the chain 3 segments");
  bad = c;
  bad.reel_rate_m_per_s[2] = std::nan("");
  refused(bad, "reel_rate_m_per_s[2] is not finite");
  bad = c;
  bad.reel_rate_m_per_s[1] = 0.01;
  refused(bad, "reel_rate_m_per_s[1] is 0.010000 m/s on segment " + sc.segments[1].name + ", which has no reel");
  bad = c;
  bad.crawler_rate_m_per_s = INFINITY;
  refused(bad, "crawler_rate_m_per_s is not finite");
  core::Scenario no_crawler = sc;
  for (auto& b : no_crawler.bodies) b.crawler.reset();
  EXPECT_FALSE(command_fits(c, no_crawler, nullptr));
}

}  // namespace
}  // namespace tecs::plant
