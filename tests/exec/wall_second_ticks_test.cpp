// Ticks counted per whole wall-clock second (apps/nodes/wall_second_ticks.hpp), fed with
// synthetic tick end times, so every count below follows from the arithmetic of the input.
#include <gtest/gtest.h>

#include "tecs/exec/wall_second_ticks.hpp"

namespace tecs::exec {
namespace {

constexpr std::int64_t kStart = 7'000'000'000;  // any CLOCK_MONOTONIC origin [ns]

TEST(WallSecondTicks, NothingBeforeTheFirstWholeSecond) {
  WallSecondTicks w(kStart);
  for (int k = 0; k < 1000; ++k) w.tick_ended(kStart + k * 50'000LL);  // 50 ms of ticks
  const auto s = w.summary();
  EXPECT_EQ(s.seconds, 0u);
  EXPECT_EQ(s.median, 0);
}

// A tick every 50 us for 3.5 s: three whole seconds of exactly 1 s / 50 us = 20,000 ticks;
// the half second in progress is not counted.
TEST(WallSecondTicks, ASteadyRateCountsTheSameEachSecond) {
  WallSecondTicks w(kStart);
  for (std::int64_t t = kStart + 50'000; t <= kStart + 3'500'000'000; t += 50'000) w.tick_ended(t);
  const auto s = w.summary();
  EXPECT_EQ(s.seconds, 3u);
  EXPECT_EQ(s.min, 19'999);  // the first second: ticks end at 50 us .. 999.95 ms
  EXPECT_EQ(s.median, 20'000);
  EXPECT_EQ(s.max, 20'000);
}

// 1 s at 20,000 ticks/s, then a 2.4 s stall, then 2 s at 10,000 ticks/s. Times from the
// start: ticks end at 50 us, 100 us, ... 1.0 s; then at 3.4001 s, 3.4002 s, ... 5.4 s. Whole
// seconds: [0,1) 19,999 (the tick at 1 s sharp belongs to the next); [1,2) 1; [2,3) 0, a
// second with no tick; [3,4) 5,999 (3.4001 .. 3.9999 s); [4,5) 10,000; [5,6) is in progress.
TEST(WallSecondTicks, AStallCountsItsEmptySeconds) {
  WallSecondTicks w(kStart);
  std::int64_t t = kStart;
  for (int k = 0; k < 20'000; ++k) w.tick_ended(t += 50'000);
  t += 2'400'000'000;
  for (int k = 0; k < 20'000; ++k) w.tick_ended(t += 100'000);
  const auto s = w.summary();
  EXPECT_EQ(s.seconds, 5u);
  EXPECT_EQ(s.min, 0);
  EXPECT_EQ(s.median, 5'999);  // of 0, 1, 5,999, 10,000, 19,999
  EXPECT_EQ(s.max, 19'999);
}

// An even number of whole seconds: the median is the mean of the middle two.
TEST(WallSecondTicks, TheMedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  WallSecondTicks w(kStart);
  std::int64_t t = kStart;
  for (const int per_second : {10, 20, 40, 80}) {
    for (int k = 0; k < per_second; ++k) w.tick_ended(t + (k * 1'000'000'000LL) / per_second);
    t += 1'000'000'000;
  }
  w.tick_ended(t);  // closes the fourth second
  const auto s = w.summary();
  EXPECT_EQ(s.seconds, 4u);
  EXPECT_EQ(s.min, 10);
  EXPECT_EQ(s.median, 30);  // (20 + 40) / 2
  EXPECT_EQ(s.max, 80);
}

// A day of real time at 100 Hz, each tick ending up to 3 ms early or late: every second holds
// 100 ticks, or 99 or 101 where a tick near the boundary fell to the other side (the jitter is
// under half a period, so never more). The jitter repeats every 7 ticks, so the counts do
// too: of the 86,400 whole seconds, 37,029 hold 99 ticks, 12,343 hold 100 and 37,028 hold 101
// (the same arithmetic done independently, in Python). Only those three counts are kept:
// memory does not grow with the length of the run.
TEST(WallSecondTicks, ADayOfRealTimeKeepsOnlyItsDistinctCounts) {
  WallSecondTicks w(kStart);
  constexpr std::int64_t kPeriod = 10'000'000;  // 100 Hz [ns]
  for (std::int64_t k = 1; k <= 8'640'000; ++k) {
    const std::int64_t jitter = ((k * 7919) % 7 - 3) * 1'000'000;  // -3 .. +3 ms
    w.tick_ended(kStart + k * kPeriod + jitter);
  }
  const auto s = w.summary();
  EXPECT_EQ(s.seconds, 86'400u);  // the last tick ends at 86,400 s sharp (jitter 0): it closes the last second
  EXPECT_EQ(s.median, 100);       // ranks 43,199 and 43,200 both fall among the 100s
  EXPECT_EQ(s.min, 99);
  EXPECT_EQ(s.max, 101);
  EXPECT_EQ(w.distinct_counts(), 3u);
}

// A stall of an hour (a node stopped and continued, say) is 3,600 empty seconds, counted at
// once when the next tick ends.
TEST(WallSecondTicks, AnHourWithoutATickIsThreeThousandSixHundredEmptySeconds) {
  WallSecondTicks w(kStart);
  w.tick_ended(kStart + 500'000'000);        // 0.5 s: the first second holds 1 tick
  w.tick_ended(kStart + 3'601'500'000'000);  // 3601.5 s
  w.tick_ended(kStart + 3'602'000'000'000);  // closes [3601, 3602) with 1 tick
  const auto s = w.summary();
  EXPECT_EQ(s.seconds, 3'602u);  // [0,1) 1 tick, [1,3601) 3,600 empty, [3601,3602) 1 tick
  EXPECT_EQ(s.min, 0);
  EXPECT_EQ(s.median, 0);
  EXPECT_EQ(s.max, 1);
  EXPECT_EQ(w.distinct_counts(), 2u);
}

}  // namespace
}  // namespace tecs::exec
