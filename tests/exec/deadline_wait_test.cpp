// The rate group's wait for its deadline (apps/nodes/deadline_wait.hpp): never early, and it
// gives way to a stop. How late it is depends on the machine: measured by the stack benchmark
// (bench/stack_bench.sh), never asserted here.
#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <csignal>
#include <thread>

#include "sched_fifo.hpp"
#include "tecs/exec/clock.hpp"
#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/deadline_wait.hpp"

namespace tecs::exec {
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
  StopFlag stop{0};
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
  StopFlag stop{1};
  const std::int64_t deadline = monotonic_ns() + 10'000'000'000LL;
  wait_until_deadline(deadline, spin_window_ns(10'000'000), &stop);
  EXPECT_LT(monotonic_ns(), deadline);
}

// Runs body on a new thread that starts under SCHED_FIFO at priority 1 on `cpu` (so it never
// runs anywhere else, or under another policy), and joins it; false if not permitted.
bool run_fifo_on(int cpu, void (*body)(void*), void* arg) {
  struct Call {
    void (*body)(void*);
    void* arg;
  } call{body, arg};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  sched_param p{};
  p.sched_priority = 1;
  pthread_attr_setaffinity_np(&attr, sizeof set, &set);
  pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
  pthread_attr_setschedpolicy(&attr, SCHED_FIFO);
  pthread_attr_setschedparam(&attr, &p);
  pthread_t thread;
  const int rc = pthread_create(
      &thread, &attr,
      [](void* c) -> void* {
        static_cast<Call*>(c)->body(static_cast<Call*>(c)->arg);
        return nullptr;
      },
      &call);
  pthread_attr_destroy(&attr);
  if (rc != 0) return false;
  pthread_join(thread, nullptr);
  return true;
}

// Under SCHED_FIFO (--rt-priority) a thread is not preempted by another of its own priority, so
// a spin that did not yield would keep a DDS receive thread on its CPU waiting until the
// deadline. Two FIFO threads of one priority on one CPU: the first spins towards a deadline 2 s
// away, the second, made runnable during that spin, asks it to stop. It can only run if the
// spin yields: the wait then returns long before its deadline. (Without the yield it would
// return at the deadline, 2 s later: an order of events, not a speed, is what is checked.)
TEST(DeadlineWait, UnderSchedFifoTheSpinLetsAThreadOfItsPriorityRun) {
  struct Shared {
    StopFlag stop{0};
    std::atomic<bool> spinning{false};
    std::int64_t deadline = 0, returned = 0;
    int cpu = 0;
  } shared;
  shared.cpu = available_cpus().back();
  if (!tecs::testing::may_use_sched_fifo()) {
    GTEST_SKIP() << "this process may not use SCHED_FIFO (no CAP_SYS_NICE, RLIMIT_RTPRIO 0)";
  }
  std::thread waiter([&shared] {
    run_fifo_on(
        shared.cpu,
        [](void* a) {
          auto& s = *static_cast<Shared*>(a);
          s.deadline = monotonic_ns() + 2'000'000'000LL;
          s.spinning = true;
          wait_until_deadline(s.deadline, 2'000'000'000LL, &s.stop);  // all spin, no sleep
          s.returned = monotonic_ns();
        },
        &shared);
  });
  while (!shared.spinning) std::this_thread::yield();
  ASSERT_TRUE(run_fifo_on(
      shared.cpu, [](void* a) { static_cast<Shared*>(a)->stop = 1; }, &shared));
  waiter.join();
  EXPECT_EQ(shared.stop.load(), 1);
  EXPECT_LT(shared.returned, shared.deadline) << "the spin kept a thread of its own priority off the CPU until the deadline";
}

}  // namespace
}  // namespace tecs::exec
