// Natural-length bookkeeping with reels and a moving elevator; no negative tension ever.
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/plant/plant.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

// Reel on the lower tether pays out 0.5 m/s (0.1 m/s^2 limit) while the elevator climbs at
// 1 m/s (0.01 m/s^2 limit) for 300 s. Closed forms: the lower tether gains 1.25 + 0.5 * 295 =
// 148.75 m; the crawler travels 50 + 1 * 200 = 250 m; the upper tether's total natural
// length (inner + outer) is unchanged. Tolerance 1e-9 m: sums of 3000 closed-form pieces.
TEST(ActuatorSet, ReelAndCrawlerMoveNaturalLengthExactly) {
  core::Scenario sc = testing::paper_chain(300.0, 10.0, 0.1);
  Plant p(sc);
  const auto initial = p.actuators().deployed_lengths_m();
  ActuatorCommands cmd = p.actuators().zero_commands();
  cmd.reel_rate_m_per_s[0] = 0.5;
  cmd.crawler_rate_m_per_s = 1.0;
  p.apply(cmd);
  double min_tension = INFINITY;
  testing::run_plant(p, [&](const Plant& pl) {
    for (const auto& s : pl.measure().segments) min_tension = std::min(min_tension, s.tension_N);
  });
  const auto& now = p.actuators().deployed_lengths_m();
  EXPECT_NEAR(now[0] - initial[0], 148.75, 1e-8);
  EXPECT_NEAR(p.actuators().crawler_travel_m(), 250.0, 1e-8);
  EXPECT_NEAR(now[1] - initial[1], 250.0, 1e-8);
  EXPECT_NEAR(now[2] - initial[2], -250.0, 1e-8);
  EXPECT_NEAR((now[1] + now[2]) - (initial[1] + initial[2]), 0.0, 1e-8);
  EXPECT_GE(min_tension, 0.0);
  // What the measurements report is the closed form too, not only the bookkeeping.
  const auto m = p.measure();
  EXPECT_NEAR(m.segments[0].deployed_length_m - initial[0], 148.75, 1e-8);
  EXPECT_NEAR(m.segments[1].deployed_length_m - initial[1], 250.0, 1e-8);
  EXPECT_NEAR(m.crawler_travel_m, 250.0, 1e-8);
  EXPECT_DOUBLE_EQ(m.crawler_rate_m_per_s, 1.0);
}

// Paying the lower tether out at 5 m/s: the gravity gradient (3 Omega^2 d = 0.04 m/s^2 at
// 10.5 km) takes the lower platform away far slower than that, so once the ~67 m of stretch is
// paid out the tether is slack until the platform catches up. The tension is exactly zero then,
// and never negative at any tick.
TEST(ActuatorSet, SlackTetherCarriesZeroNeverNegative) {
  core::Scenario sc = testing::paper_chain(200.0, 10.0, 0.1);
  sc.segments[0].reel->limits = core::ActuatorLimits{5.0, 1.0};
  Plant p(sc);
  ActuatorCommands cmd = p.actuators().zero_commands();
  cmd.reel_rate_m_per_s[0] = 5.0;
  p.apply(cmd);
  int slack_ticks = 0;
  double min_tension = INFINITY;
  testing::run_plant(p, [&](const Plant& pl) {
    const double t = pl.measure().segments[0].tension_N;
    min_tension = std::min(min_tension, t);
    if (t == 0.0) ++slack_ticks;
  });
  EXPECT_GE(min_tension, 0.0);
  EXPECT_GT(slack_ticks, 100);
}

// Malformed commands are refused with the tick named, never turned into motion.
TEST(ActuatorSet, RefusesBadCommands) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  Plant p(sc);
  ActuatorCommands cmd = p.actuators().zero_commands();
  cmd.reel_rate_m_per_s[1] = 0.2;  // upper_inner has no reel
  p.apply(cmd);
  try {
    p.step();
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tick 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no reel"), std::string::npos) << e.what();
  }
  cmd = p.actuators().zero_commands();
  cmd.crawler_rate_m_per_s = std::nan("");
  p.apply(cmd);
  EXPECT_THROW(p.step(), std::invalid_argument);
  cmd = p.actuators().zero_commands();
  cmd.reel_rate_m_per_s.pop_back();
  p.apply(cmd);
  EXPECT_THROW(p.step(), std::invalid_argument);
}

// Driving the elevator down into the Station is the end of travel: refused, naming the tick
// and the segment, before the natural length reaches 1 m.
TEST(ActuatorSet, EndOfTravelIsAnError) {
  core::Scenario sc = testing::paper_chain(2000.0, 10.0, 0.1);
  sc.segments[1].natural_length_m = 30.0;
  Plant p(sc);
  ActuatorCommands cmd = p.actuators().zero_commands();
  cmd.crawler_rate_m_per_s = -2.0;
  p.apply(cmd);
  try {
    testing::run_plant(p, [](const Plant&) {});
    FAIL() << "expected end of travel";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("segment 1"), std::string::npos) << what;
    EXPECT_NE(what.find("end of travel"), std::string::npos) << what;
  }
  EXPECT_GE(p.actuators().deployed_lengths_m()[1], kMinimumNaturalLength_m);
}

}  // namespace
}  // namespace tecs::plant
