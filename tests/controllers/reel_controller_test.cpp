// The reel-controller interface: registry, lifecycle, refusal of bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "sensor_frames.hpp"
#include "test_scenarios.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/reel_controller.hpp"

namespace tecs::controllers {
namespace {

TEST(ReelController, EveryNamedImplementationAnswersAtRestWithRest) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  for (const auto& name : reel_controller_names()) {
    auto c = make_reel_controller(name);
    EXPECT_EQ(c->name(), name);
    c->configure(sc);
    c->activate(rest);
    const core::ReelCommand cmd = c->update(0, 100'000'000, rest);
    ASSERT_EQ(cmd.reel_rate_m_per_s.size(), 3u) << name;
    for (double r : cmd.reel_rate_m_per_s) EXPECT_NEAR(r, 0.0, 1e-12) << name;
    EXPECT_NEAR(cmd.crawler_rate_m_per_s, 0.0, 1e-12) << name;
  }
  EXPECT_THROW(make_reel_controller("bang_bang"), ControlError);
}

TEST(ReelController, LifecycleOrderIsEnforced) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  auto c = make_reel_controller("paper");
  EXPECT_THROW(c->activate(rest), ControlError);
  EXPECT_THROW(c->update(0, 100'000'000, rest), ControlError);
  c->configure(sc);
  EXPECT_THROW(c->update(0, 100'000'000, rest), ControlError);
  c->activate(rest);
  EXPECT_NO_THROW(c->update(0, 100'000'000, rest));
  EXPECT_THROW(c->update(0, 0, rest), ControlError);
  EXPECT_THROW(c->update(5, 100'000'000, rest), ControlError);  // sensors from another time
  c->deactivate();
  EXPECT_THROW(c->update(0, 100'000'000, rest), ControlError);
}

// A NaN anywhere in the sensors is refused with the tick and the field, never commanded on.
TEST(ReelController, RefusesNonFiniteSensors) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  auto c = make_reel_controller("paper");
  c->configure(sc);
  c->activate(rest);
  core::SensorFrame bad = rest;
  bad.tick = 42;
  bad.time_ns = 4'200'000'000;
  bad.bodies[3].position_m.x() = INFINITY;
  try {
    c->update(bad.time_ns, 100'000'000, bad);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("tick 42"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bodies[3].position_m"), std::string::npos) << e.what();
  }
  // A segment's field is named with its index (the names are made only for the error).
  bad = rest;
  bad.tick = 7;
  bad.time_ns = 700'000'000;
  bad.segments[1].temperature_K = NAN;
  try {
    c->update(bad.time_ns, 100'000'000, bad);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("tick 7: segments[1].temperature_K is not finite"), std::string::npos) << e.what();
  }
  bad.segments[1].temperature_K = rest.segments[1].temperature_K;
  bad.segments[0].deployed_length_m = 0.0;
  try {
    c->update(bad.time_ns, 100'000'000, bad);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("tick 7: segments[0].deployed_length_m must be > 0 m"), std::string::npos) << e.what();
  }
  bad = rest;
  bad.segments.pop_back();
  EXPECT_THROW(c->update(0, 100'000'000, bad), ControlError);
}

}  // namespace
}  // namespace tecs::controllers
