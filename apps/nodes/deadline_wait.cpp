#include "deadline_wait.hpp"

#include <algorithm>
#include <cerrno>
#include <ctime>

#include "node_options.hpp"

namespace tecs::nodes {

std::int64_t spin_window_ns(std::int64_t control_period_ns) { return std::min<std::int64_t>(200'000, control_period_ns / 10); }

void wait_until_deadline(std::int64_t deadline_ns, std::int64_t spin_ns, const volatile std::sig_atomic_t* stop) {
  if (*stop) return;
  const std::int64_t wake_ns = deadline_ns - std::max<std::int64_t>(spin_ns, 0);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(wake_ns / 1'000'000'000LL);
  ts.tv_nsec = static_cast<long>(wake_ns % 1'000'000'000LL);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !*stop) {
  }
  // A plain spin on the clock (vDSO, no system call): at most spin_ns, once per period.
  while (!*stop && monotonic_ns() < deadline_ns) {
  }
}

}  // namespace tecs::nodes
