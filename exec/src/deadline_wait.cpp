#include "tecs/exec/deadline_wait.hpp"

#include <algorithm>
#include <cerrno>
#include <ctime>

#include <sched.h>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/real_time_priority.hpp"

namespace tecs::exec {

std::int64_t spin_window_ns(std::int64_t control_period_ns) { return std::min<std::int64_t>(200'000, control_period_ns / 10); }

void wait_until_deadline(std::int64_t deadline_ns, std::int64_t spin_ns, const StopFlag* stop) {
  if (stop->load(std::memory_order_relaxed) != 0) return;
  const std::int64_t wake_ns = deadline_ns - std::max<std::int64_t>(spin_ns, 0);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(wake_ns / 1'000'000'000LL);
  ts.tv_nsec = static_cast<long>(wake_ns % 1'000'000'000LL);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && stop->load(std::memory_order_relaxed) == 0) {
  }
  // A plain spin on the clock (vDSO, no system call): at most spin_ns, once per period. Under
  // SCHED_FIFO (--rt-priority) a thread is not preempted by another of its priority, so the
  // spin yields each turn: a DDS receive thread of the node (or of another node on this CPU)
  // runs when it has work instead of waiting out the spin (docs/dds.md, real time).
  static thread_local const bool yield = running_real_time();  // set before the rate group starts
  while (stop->load(std::memory_order_relaxed) == 0 && monotonic_ns() < deadline_ns) {
    if (yield) sched_yield();
  }
}

}  // namespace tecs::exec
