#pragma once
// Waiting for a rate group's deadline on CLOCK_MONOTONIC. A sleeping thread is woken late by
// the timer: on the 2-core build VM by 82 µs at the median (p99 0.12 ms) even with 1 ns of
// timer slack. So the wait sleeps until a little before the deadline and spins the rest:
// spinning the last 200 µs takes the median to 0.1 µs and the p99 to 19 µs (docs/dds.md,
// "Real time"), for 2 % of a CPU at 100 Hz.

#include <cstdint>

#include "tecs/exec/stop_signal.hpp"

namespace tecs::exec {

//! How long before a deadline to stop sleeping and spin [ns]: 200 µs, and at most a tenth of
//! the control period (100 µs at 1 kHz). Real-time safe.
std::int64_t spin_window_ns(std::int64_t control_period_ns);

//! Returns at the deadline (CLOCK_MONOTONIC, ns), not before, or as soon as *stop is set:
//! an absolute sleep until deadline - spin_ns, then a spin on the clock (yielding the CPU each
//! turn when the thread ran under a real-time policy at its first wait). Real-time safe: the
//! sleep is the point of it; it allocates nothing.
void wait_until_deadline(std::int64_t deadline_ns, std::int64_t spin_ns, const StopFlag* stop);

}  // namespace tecs::exec
