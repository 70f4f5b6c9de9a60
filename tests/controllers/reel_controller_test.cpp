// The reel-controller interface: registry, lifecycle, the guidance's feed-forward in every
// command, refusal of bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "sensor_frames.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "test_scenarios.hpp"

namespace tecs::controllers {
namespace {

constexpr std::int64_t kPeriod_ns = 100'000'000;

core::ActuatorCommand update(ReelController& c, const core::SensorFrame& f, const core::Guidance* g = nullptr,
                             std::int64_t period_ns = kPeriod_ns) {
  core::ActuatorCommand out;
  c.update(f.time_ns, period_ns, f, g, out);
  return out;
}

core::Guidance guidance_for(std::int64_t tick, std::vector<double> reels, double crawler) {
  core::Guidance g;
  g.tick = tick;
  g.planned_from_tick = tick - 1;
  g.reel_feedforward_m_per_s = std::move(reels);
  g.crawler_rate_m_per_s = crawler;
  return g;
}

TEST(ReelController, EveryNamedImplementationAnswersAtRestWithRest) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  for (const auto& name : reel_controller_names()) {
    auto c = make_reel_controller(name);
    EXPECT_EQ(c->name(), name);
    c->configure(sc);
    c->activate(rest);
    const core::ActuatorCommand cmd = update(*c, rest);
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
  core::ActuatorCommand out;
  EXPECT_EQ(c->state(), ControllerLifecycle::State::unconfigured);
  EXPECT_THROW(c->activate(rest), ControlError);
  EXPECT_THROW(update(*c, rest), ControlError);
  c->configure(sc);
  EXPECT_EQ(c->state(), ControllerLifecycle::State::inactive);
  EXPECT_THROW(update(*c, rest), ControlError);
  c->activate(rest);
  EXPECT_TRUE(c->active());
  EXPECT_THROW(c->activate(rest), ControlError);
  EXPECT_THROW(c->configure(sc), ControlError);  // deactivate first
  EXPECT_THROW(c->cleanup(), ControlError);
  EXPECT_NO_THROW(update(*c, rest));
  EXPECT_THROW(update(*c, rest, nullptr, 0), ControlError);
  EXPECT_THROW(c->update(5, kPeriod_ns, rest, nullptr, out), ControlError);  // sensors from another time
  c->deactivate();
  EXPECT_EQ(c->state(), ControllerLifecycle::State::inactive);
  EXPECT_THROW(update(*c, rest), ControlError);
  c->cleanup();
  EXPECT_EQ(c->state(), ControllerLifecycle::State::unconfigured);
  EXPECT_THROW(c->activate(rest), ControlError);
  c->configure(sc);  // and round again
  c->activate(rest);
  EXPECT_NO_THROW(update(*c, rest));
}

// The command is every actuator's: the guidance's feed-forward on each reel and on the crawler,
// plus the dampers' corrections (none at rest), so that the plant applies it as it is.
TEST(ReelController, TheGuidancesFeedForwardIsInEveryCommand) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  for (const auto& name : reel_controller_names()) {
    auto c = make_reel_controller(name);
    c->configure(sc);
    c->activate(rest);
    const core::Guidance g = guidance_for(0, {0.03, 0.0, 0.0}, 0.3);
    const core::ActuatorCommand cmd = update(*c, rest, &g);
    EXPECT_EQ(cmd.tick, 0);
    EXPECT_NEAR(cmd.reel_rate_m_per_s[0], 0.03, 1e-12) << name;
    EXPECT_EQ(cmd.reel_rate_m_per_s[1], 0.0) << name;
    EXPECT_NEAR(cmd.crawler_rate_m_per_s, 0.3, 1e-12) << name;
  }
}

// The longitudinal damper must not damp a commanded crawl: the feed-forward this controller
// applied over the tick just ended is what each segment's length rate is expected to be. The
// elevator climbing at the crawler's commanded rate (segment 1 below it lengthening, segment 2
// above it shortening, at that rate) gets no correction once that feed-forward is in force;
// the same motion with none commanded is damped (the derivative term -2 zeta/w L' of
// longitudinal_damper.hpp hauls against it).
TEST(ReelController, TheDamperLeavesTheFeedForwardInForceAlone) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.control.in_plane_damping = false;
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  const double crawl_m_per_s = 0.5;
  core::SensorFrame climbing = testing::equilibrium_frame(sc, 1, kPeriod_ns);
  climbing.bodies[2].velocity_m_per_s = Eigen::Vector3d(0.0, 0.0, -crawl_m_per_s);  // z points to the Earth

  auto commanded = make_reel_controller("paper");
  commanded->configure(sc);
  commanded->activate(rest);
  const core::Guidance g0 = guidance_for(0, {0.0, 0.0, 0.0}, crawl_m_per_s);
  EXPECT_NEAR(update(*commanded, rest, &g0).crawler_rate_m_per_s, crawl_m_per_s, 1e-12);  // the crawl starts over tick 0
  const core::Guidance g1 = guidance_for(1, {0.0, 0.0, 0.0}, crawl_m_per_s);
  const core::ActuatorCommand on = update(*commanded, climbing, &g1);
  EXPECT_NEAR(on.crawler_rate_m_per_s, crawl_m_per_s, 1e-9);
  EXPECT_NEAR(on.reel_rate_m_per_s[2], 0.0, 1e-9);

  auto uncommanded = make_reel_controller("paper");
  uncommanded->configure(sc);
  uncommanded->activate(rest);
  update(*uncommanded, rest);
  const core::ActuatorCommand off = update(*uncommanded, climbing);
  EXPECT_LT(off.crawler_rate_m_per_s, -1e-3);  // hauls against a motion nobody commanded
  EXPECT_GT(std::abs(off.reel_rate_m_per_s[2]), 1e-3);
}

// Guidance that is not for this tick, does not fit the chain, or is not finite is refused with
// the tick and the field, before the law runs.
TEST(ReelController, RefusesGuidanceThatDoesNotFit) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  auto c = make_reel_controller("paper");
  c->configure(sc);
  c->activate(rest);
  auto refused = [&](const core::Guidance& g, const std::string& words) {
    try {
      update(*c, rest, &g);
      ADD_FAILURE() << "accepted, expected: " << words;
    } catch (const ControlError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused(guidance_for(3, {0.0, 0.0, 0.0}, 0.0), "tick 0: guidance is for tick 3");
  refused(guidance_for(0, {0.0, 0.0}, 0.0), "has 2 reel feed-forwards");
  refused(guidance_for(0, {NAN, 0.0, 0.0}, 0.0), "tick 0: guidance reel_feedforward_m_per_s[0] is not finite");
  refused(guidance_for(0, {0.0, 0.0, 0.0}, INFINITY), "guidance crawler_rate_m_per_s is not finite");
  refused(guidance_for(0, {0.0, 0.1, 0.0}, 0.0), "reel_feedforward_m_per_s[1] is 0.1");  // segment 1 has no reel
  EXPECT_NO_THROW(update(*c, rest, nullptr));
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
    update(*c, bad);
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
    update(*c, bad);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("tick 7: segments[1].temperature_K is not finite"), std::string::npos) << e.what();
  }
  bad.segments[1].temperature_K = rest.segments[1].temperature_K;
  bad.segments[0].deployed_length_m = 0.0;
  try {
    update(*c, bad);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("tick 7: segments[0].deployed_length_m must be > 0 m"), std::string::npos) << e.what();
  }
  bad = rest;
  bad.segments.pop_back();
  EXPECT_THROW(update(*c, bad), ControlError);
}

}  // namespace
}  // namespace tecs::controllers
