#include <algorithm>
#include <chrono>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/nodes/health_report.hpp"
#include "tick_node_impl.hpp"

namespace tecs::nodes::detail {

core::ExitStatus TickNode::realtime() {
  // The first frame anchors the schedule.
  std::int64_t k = 0;
  {
    std::unique_lock<std::mutex> held(state_.lock);
    while (inputs_.frames.newest_tick() < 0) {
      state_.changed.wait_for(held, std::chrono::milliseconds(10));
      if (auto end = supervision_.check(held, "")) return *end;
    }
    k = inputs_.frames.newest_tick();
  }
  const std::int64_t phase_ns = period_ns_ / 4;
  exec::RateGroup rg(period_ns_, inputs_.frames.arrival_ns(k) - k * period_ns_ + phase_ns);
  supervision_.set_health(&*health_writer_, &rg.health(), period_ns_);
  const core::ExitStatus status = run_cycles(rg, k, phase_ns);
  nlohmann::json report;
  {
    std::lock_guard<std::mutex> hold(state_.lock);
    report = health_json(spec_.name, dds::TimeMode::realtime, period_ns_, rg.health(), &rg.period_errors());
  }
  report["retransmitted_bytes"] = output_.retransmitted_bytes();
  supervision_.publish_health(state_.last_tick);
  supervision_.set_health(nullptr, nullptr, period_ns_);
  if (!write_health_report(opt_.health_report, report) && status == core::ExitStatus::success) return core::ExitStatus::lost_data;
  return status;
}

core::ExitStatus TickNode::run_cycles(exec::RateGroup& rg, std::int64_t k, std::int64_t phase_ns) {
  for (;;) {
    if (!rg.wait_for_cycle(k, exec::stop_flag())) {
      std::unique_lock<std::mutex> held(state_.lock);
      return supervision_.check(held, "").value_or(core::ExitStatus::stopped);
    }
    std::unique_lock<std::mutex> held(state_.lock);
    if (auto end = supervision_.check(held, "")) return *end;
    // The tick's inputs, waited for until the end of its input window, half a period after the
    // cycle's deadline: a plant a little late costs no command (docs/dds.md, real time).
    const std::chrono::steady_clock::time_point window_end{std::chrono::nanoseconds(rg.deadline_ns(k) + period_ns_ / 2)};
    state_.input_arrived.wait_until(held, window_end,
                                    [&] { return inputs_.in(k) || state_.finished || state_.error || exec::stop_requested(); });
    try {
      cycle_.run(k, true, rg.health());
    } catch (const std::exception& e) {  // a write failed: DDS itself
      state_.error = e.what();
    }
    held.unlock();
    rg.cycle_done(k);
    // The earliest arrival so far anchors the schedule.
    const std::int64_t arrival = inputs_.frames.arrival_ns(k);
    if (arrival > 0 && arrival - k * period_ns_ + phase_ns < rg.origin_ns()) rg.set_origin(arrival - k * period_ns_ + phase_ns);
    // Fallen behind: run the cycle now due, the ones skipped counted as slips.
    const std::int64_t due = rg.current_cycle(exec::monotonic_ns());
    if (due > k + 1) rg.health().slips += due - (k + 1);
    k = std::max(k + 1, due);
  }
}

}  // namespace tecs::nodes::detail
