// A rate group of the executive (exec/rate_group.hpp): deadlines at origin + k * period, the
// wake-up error recorded, slips and the longest cycle counted. Timing is asserted only where
// the order of events is guaranteed (a wait never returns before its deadline; work that
// outlasts a whole period is a slip), never how late a busy machine wakes a thread.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/rate_group.hpp"

namespace tecs::exec {
namespace {

constexpr std::int64_t kMs = 1'000'000;
const StopFlag kNoStop{0};

TEST(RateGroup, EveryCycleStartsAtOrAfterItsDeadline) {
  const std::int64_t origin = monotonic_ns() + 5 * kMs;
  RateGroup rg(2 * kMs, origin);
  for (std::int64_t k = 0; k < 20; ++k) {
    ASSERT_TRUE(rg.wait_for_cycle(k, &kNoStop));
    EXPECT_GE(monotonic_ns(), origin + k * 2 * kMs);
    EXPECT_GE(rg.health().last_period_error_ns, 0);
    rg.cycle_done(k);
  }
  EXPECT_EQ(rg.health().cycles, 20);
  EXPECT_EQ(rg.period_errors().count(), 20u);
  EXPECT_GE(rg.period_errors().min(), 0);
}

TEST(RateGroup, WorkPastTheNextDeadlineIsASlipAndTheLongestCycleIsKept) {
  RateGroup rg(1 * kMs, monotonic_ns());
  ASSERT_TRUE(rg.wait_for_cycle(0, &kNoStop));
  std::this_thread::sleep_for(std::chrono::milliseconds(3));  // three periods of work
  rg.cycle_done(0);
  EXPECT_EQ(rg.health().slips, 1);
  EXPECT_GE(rg.health().max_cycle_ns, 3 * kMs);
  // Three periods have gone: the cycle due now is at least 3.
  EXPECT_GE(rg.current_cycle(monotonic_ns()), 3);
}

TEST(RateGroup, AStopEndsTheWait) {
  RateGroup rg(1 * kMs, monotonic_ns() + 10'000 * kMs);  // due in 10 s
  const StopFlag stop{1};
  const std::int64_t before = monotonic_ns();
  EXPECT_FALSE(rg.wait_for_cycle(0, &stop));
  EXPECT_LT(monotonic_ns() - before, 5'000 * kMs);
  EXPECT_EQ(rg.period_errors().count(), 0u);
}

TEST(RateGroup, TheScheduleCanMove) {
  RateGroup rg(10 * kMs, 1'000 * kMs);
  EXPECT_EQ(rg.deadline_ns(3), 1'030 * kMs);
  rg.set_origin(500 * kMs);
  EXPECT_EQ(rg.deadline_ns(3), 530 * kMs);
  EXPECT_EQ(rg.current_cycle(499 * kMs), 0);
  EXPECT_EQ(rg.current_cycle(545 * kMs), 4);
}

TEST(RateGroup, ANodeDrivenByItsInputCountsItsCycles) {
  RateGroupHealth h;
  count_cycle(h, 100, 350);
  count_cycle(h, 400, 500);
  EXPECT_EQ(h.cycles, 2);
  EXPECT_EQ(h.max_cycle_ns, 250);
  EXPECT_EQ(h.slips, 0);
}

TEST(RateGroup, AZeroPeriodIsRefused) { EXPECT_THROW(RateGroup(0, 0), std::invalid_argument); }

}  // namespace
}  // namespace tecs::exec
