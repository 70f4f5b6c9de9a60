#pragma once
// A rate group of the flight-side executive (F Prime's ActiveRateGroup): cycle j is due at
// origin + j * period on CLOCK_MONOTONIC. The group sleeps until the deadline (absolute sleep,
// then a spin of the last window: deadline_wait.hpp), runs the cycle's work, and counts its own
// health, which the node publishes as telemetry (tecs/RateGroupHealth):
//   - the wake-up error of every cycle (start minus deadline), in fixed memory
//     (period_error_histogram.hpp);
//   - slips: cycles whose work ended past the next cycle's deadline;
//   - the longest cycle's work;
//   - what the work itself reports: late inputs, commands held, inputs refused.
// The same health counters serve a node in lockstep, whose cycles are driven by its input
// (no deadline, no period error).
//
// Real-time safety: every method but the constructor is real-time safe (no allocation; the
// wait sleeps and spins, the reason it exists). One thread runs the group.

#include <cstdint>

#include "tecs/exec/period_error_histogram.hpp"
#include "tecs/exec/stop_signal.hpp"

namespace tecs::exec {

//! What a rate group counts. Plain numbers, the payload of tecs/RateGroupHealth.
struct RateGroupHealth {
  std::int64_t cycles = 0;                //!< cycles run
  std::int64_t slips = 0;                 //!< cycles whose work ended past the next deadline
  std::int64_t max_cycle_ns = 0;          //!< longest cycle's work [ns]
  std::int64_t last_period_error_ns = 0;  //!< the last cycle's start minus its deadline [ns]
  std::int64_t late_inputs = 0;           //!< cycles on which an input it needed had not come (or was stale)
  std::int64_t held_commands = 0;         //!< cycles that sent the last safe command again instead of a new one
  std::int64_t refused_inputs = 0;        //!< inputs refused as malformed or not finite
};

class RateGroup {
 public:
  //! origin_ns: when cycle 0 is due [CLOCK_MONOTONIC ns]; period_ns > 0. Sets the calling
  //! thread's timer slack to 1 ns (the kernel's default 50 us would batch its wake-ups late).
  RateGroup(std::int64_t period_ns, std::int64_t origin_ns);

  //! Sleeps until cycle `cycle` is due, or until *stop is set (returns false). Records the
  //! cycle's wake-up error. Real-time safe.
  bool wait_for_cycle(std::int64_t cycle, const StopFlag* stop);
  //! The cycle started by wait_for_cycle is done: its time and a slip are counted. Real-time safe.
  void cycle_done(std::int64_t cycle);
  //! The cycle a group that has fallen behind should run next: the last one already due at
  //! now_ns (cycles in between are skipped and counted as slips by the caller's choice).
  std::int64_t current_cycle(std::int64_t now_ns) const;

  //! Moves the schedule: cycle j is due at origin_ns + j * period from now on. Real-time safe.
  void set_origin(std::int64_t origin_ns) { origin_ns_ = origin_ns; }
  std::int64_t origin_ns() const { return origin_ns_; }
  std::int64_t period_ns() const { return period_ns_; }
  std::int64_t deadline_ns(std::int64_t cycle) const { return origin_ns_ + cycle * period_ns_; }

  RateGroupHealth& health() { return health_; }
  const RateGroupHealth& health() const { return health_; }
  const PeriodErrorHistogram& period_errors() const { return period_errors_; }

 private:
  std::int64_t period_ns_;
  std::int64_t origin_ns_;
  std::int64_t spin_ns_;
  std::int64_t cycle_start_ns_ = 0;
  RateGroupHealth health_;
  PeriodErrorHistogram period_errors_;
};

//! Counts one cycle's work of a node driven by its input (lockstep): its time, no deadline.
//! Real-time safe.
void count_cycle(RateGroupHealth& health, std::int64_t start_ns, std::int64_t end_ns);

}  // namespace tecs::exec
