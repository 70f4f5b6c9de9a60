#include "tecs/exec/rate_group.hpp"

#include <algorithm>
#include <stdexcept>

#include <sys/prctl.h>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/deadline_wait.hpp"

namespace tecs::exec {

RateGroup::RateGroup(std::int64_t period_ns, std::int64_t origin_ns)
    : period_ns_(period_ns), origin_ns_(origin_ns), spin_ns_(spin_window_ns(period_ns)) {
  if (period_ns <= 0) throw std::invalid_argument("RateGroup: period must be > 0 ns");
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
}

bool RateGroup::wait_for_cycle(std::int64_t cycle, const StopFlag* stop) {
  const std::int64_t deadline = deadline_ns(cycle);
  wait_until_deadline(deadline, spin_ns_, stop);
  if (stop->load(std::memory_order_relaxed) != 0) return false;
  cycle_start_ns_ = monotonic_ns();
  health_.last_period_error_ns = cycle_start_ns_ - deadline;
  period_errors_.add(health_.last_period_error_ns);
  return true;
}

void RateGroup::cycle_done(std::int64_t cycle) {
  const std::int64_t end = monotonic_ns();
  count_cycle(health_, cycle_start_ns_, end);
  if (end > deadline_ns(cycle + 1)) ++health_.slips;
}

std::int64_t RateGroup::current_cycle(std::int64_t now_ns) const {
  if (now_ns < origin_ns_) return 0;
  return (now_ns - origin_ns_) / period_ns_;
}

void count_cycle(RateGroupHealth& health, std::int64_t start_ns, std::int64_t end_ns) {
  ++health.cycles;
  health.max_cycle_ns = std::max(health.max_cycle_ns, end_ns - start_ns);
}

}  // namespace tecs::exec
