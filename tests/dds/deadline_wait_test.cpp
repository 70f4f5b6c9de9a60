// The rate group's wait for its deadline (apps/nodes/deadline_wait.hpp): never early, and it
// gives way to a stop. How late it is depends on the machine: measured by the stack benchmark
// (bench/stack_bench.sh), never asserted here.
#include <gtest/gtest.h>

#include <csignal>

#include "deadline_wait.hpp"
#include "node_options.hpp"

namespace tecs::nodes {
namespace {

TEST(DeadlineWait, SpinsAtMost200usAndATenthOfThePeriod) {
  EXPECT_EQ(spin_window_ns(1'000'000'000), 200'000);  // 1 Hz
  EXPECT_EQ(spin_window_ns(10'000'000), 200'000);     // 100 Hz
  EXPECT_EQ(spin_window_ns(2'000'000), 200'000);      // 500 Hz
  EXPECT_EQ(spin_window_ns(1'000'000), 100'000);      // 1 kHz
}

// Twenty deadlines 5 ms apart, with and without the spin: each wait returns at its deadline
// or after it, never before.
TEST(DeadlineWait, NeverReturnsBeforeTheDeadline) {
  volatile std::sig_atomic_t stop = 0;
  for (const std::int64_t spin_ns : {std::int64_t{0}, spin_window_ns(5'000'000), std::int64_t{4'000'000}}) {
    const std::int64_t start = monotonic_ns();
    for (int k = 1; k <= 20; ++k) {
      const std::int64_t deadline = start + k * 5'000'000LL;
      wait_until_deadline(deadline, spin_ns, &stop);
      EXPECT_GE(monotonic_ns(), deadline) << "spin " << spin_ns << " ns, deadline " << k;
    }
  }
}

// A stop already asked for returns at once, not at a deadline 10 s away.
TEST(DeadlineWait, AStopReturnsAtOnce) {
  volatile std::sig_atomic_t stop = 1;
  const std::int64_t deadline = monotonic_ns() + 10'000'000'000LL;
  wait_until_deadline(deadline, spin_window_ns(10'000'000), &stop);
  EXPECT_LT(monotonic_ns(), deadline);
}

}  // namespace
}  // namespace tecs::nodes
