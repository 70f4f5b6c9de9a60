// The MHT crawler planner: timing, the commanded travel, the lower reel's compensation.
#include <gtest/gtest.h>

#include <cmath>

#include "sensor_frames.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/controllers/stretch_correction.hpp"
#include "tecs/core/constants.hpp"
#include "test_scenarios.hpp"

namespace tecs::controllers {
namespace {

core::Maneuver paper_crawl() {
  core::Maneuver m;
  m.start_s = 1000.0;
  m.target_distance_m = 5000.0;
  return m;  // alpha 1e-3, gamma 4, chi 0.2, sigma 1 m, compensation on: the struct's defaults
}

// Fed the chain at rest at 10 Hz: the guidance of each tick comes from the sensors of the tick
// before; it is idle until the tick that starts at t = 1000 s; then the rates sum (x 0.1 s) to
// the stretch-corrected travel (the law runs sigma past it and stops sigma short, so it ends on
// it), to 1e-6 m; the lower reel's feed-forward is m3/m1 = 0.5 of the crawler's at every tick;
// the phases come in order; the maneuver ends at t_sigma = 1000 + 9760 s (+- 20 s, its length
// depends on the travel).
TEST(CrawlerPlanner, FliesThePaperCrawl) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  auto planner = make_crawler_planner("mht");
  planner->configure(sc);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  planner->activate(rest);
  planner->request(paper_crawl());
  const double expected_travel = correct_for_stretch(sc, chain_parameters(sc), rest, 5000.0, true).natural_travel_m;
  const std::int64_t period_ns = 100'000'000;
  double travel = 0.0, first_move_s = -1.0, arrived_s = -1.0;
  int last_phase = 0;
  for (std::int64_t k = 0; k < 130000; ++k) {
    core::SensorFrame f = rest;
    f.tick = k;
    f.time_ns = k * period_ns;
    core::Guidance c;
    planner->update(f.time_ns, period_ns, f, c);
    ASSERT_EQ(c.tick, k + 1);
    ASSERT_EQ(c.planned_from_tick, k);
    const double starts_s = static_cast<double>(c.tick * period_ns) * 1e-9;  // the tick it is for
    travel += c.crawler_rate_m_per_s * 0.1;
    EXPECT_DOUBLE_EQ(c.reel_feedforward_m_per_s[0], 0.5 * c.crawler_rate_m_per_s);
    EXPECT_GE(static_cast<int>(c.phase), last_phase) << "tick " << k;
    last_phase = static_cast<int>(c.phase);
    if (c.crawler_rate_m_per_s != 0.0 && first_move_s < 0.0) first_move_s = starts_s;
    if (c.phase == core::CrawlPhase::arrived && arrived_s < 0.0) arrived_s = starts_s;
  }
  EXPECT_NEAR(first_move_s, 1000.0, 1e-9);
  EXPECT_NEAR(travel, expected_travel, 1e-6);
  EXPECT_NEAR(arrived_s, 1000.0 + 9760.0, 20.0);
  EXPECT_EQ(last_phase, static_cast<int>(core::CrawlPhase::arrived));
}

// A g-level target: 1e-3 g is 3 Omega^2 d = 9.8e-3 m/s^2 at d = 2610 m.
TEST(CrawlerPlanner, GLevelBecomesADistance) {
  const double n = 0.0011189627742465831;
  EXPECT_NEAR(distance_for_g_level(1e-3, n), 1e-3 * core::kStandardGravity_m_per_s2 / (3.0 * n * n), 1e-9);
  EXPECT_NEAR(distance_for_g_level(1e-3, n), 2611.0, 1.0);
}

// Requests it cannot fly are refused when made; bad sensors are refused every tick.
TEST(CrawlerPlanner, RefusesBadRequestsAndSensors) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  auto planner = make_crawler_planner("mht");
  planner->configure(sc);
  core::Maneuver m = paper_crawl();
  m.alpha_per_s = 0.0;
  EXPECT_THROW(planner->request(m), ControlError);
  m = paper_crawl();
  m.chi = 1.2;
  EXPECT_THROW(planner->request(m), ControlError);
  m = paper_crawl();
  m.target_g_level = 1e-3;  // both targets
  EXPECT_THROW(planner->request(m), ControlError);
  core::SensorFrame f = testing::equilibrium_frame(sc);
  core::Guidance out;
  EXPECT_THROW(planner->update(0, 100'000'000, f, out), ControlError);  // before activate
  planner->activate(f);
  f.segments[1].tension_N = std::nan("");
  try {
    planner->update(0, 100'000'000, f, out);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("segments[1].tension_N"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tick 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_crawler_planner("warp"), ControlError);
}

// The planner's lifecycle is the reel controller's (controller_lifecycle.hpp).
TEST(CrawlerPlanner, SharesTheControllersLifecycle) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const core::SensorFrame rest = testing::equilibrium_frame(sc);
  auto planner = make_crawler_planner("mht");
  EXPECT_EQ(planner->state(), ControllerLifecycle::State::unconfigured);
  EXPECT_THROW(planner->request(paper_crawl()), ControlError);
  planner->configure(sc);
  planner->activate(rest);
  EXPECT_TRUE(planner->active());
  EXPECT_THROW(planner->cleanup(), ControlError);
  planner->deactivate();
  core::Guidance out;
  EXPECT_THROW(planner->update(0, 100'000'000, rest, out), ControlError);
  planner->cleanup();
  EXPECT_EQ(planner->state(), ControllerLifecycle::State::unconfigured);
}

}  // namespace
}  // namespace tecs::controllers
