#include <fmt/format.h>

#include <algorithm>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tick_node_parts.hpp"

namespace tecs::nodes::detail {

namespace {
constexpr std::int64_t kSecond_ns = 1'000'000'000LL;
}  // namespace

void Supervision::publish_health(std::int64_t tick) const {
  if (!health_writer_ || !health_) return;
  health_writer_->write(tick, std::max<std::int64_t>(tick, 0) * period_ns_, *health_);
}

std::optional<core::ExitStatus> Supervision::check(std::unique_lock<std::mutex>& held, const std::string& holding) {
  if (state_.error) {
    exec::log::error("{}", *state_.error);
    status_.write(state_.last_tick, dds::NodeState::failed, *state_.error);
    return core::ExitStatus::failed;
  }
  if (state_.finished) {
    status_.write(state_.last_tick, dds::NodeState::finished, state_.finish_message);
    return core::ExitStatus::success;
  }
  if (exec::stop_requested()) {
    status_.write(state_.last_tick, dds::NodeState::finished, "stopped by a signal");
    return core::ExitStatus::stopped;
  }
  const std::int64_t now = exec::monotonic_ns();
  if (auto end = check_silence(held, now)) return end;
  const std::int64_t last_tick = state_.last_tick;
  if (last_tick >= 0 && (last_status_ns_ == 0 || now - last_status_ns_ > kSecond_ns)) {
    held.unlock();
    status_.write(last_tick, dds::NodeState::running, holding);
    held.lock();
    publish_health(last_tick);
    last_status_ns_ = now;
  }
  return std::nullopt;
}

// A plant silent for a second is said (once, and when it is back); silent past the timeout, lost.
std::optional<core::ExitStatus> Supervision::check_silence(std::unique_lock<std::mutex>& held, std::int64_t now) {
  const std::int64_t last_tick = state_.last_tick;
  if (silence_.open() && last_tick != silent_since_tick_) {
    exec::log::warn("the plant is back at tick {}", last_tick);
    silence_.end();
  }
  // Lockstep, an answer owed (waiting for guidance): the plant waits for this node, not silent.
  if (state_.owes_answer) return std::nullopt;
  const double silent_s = static_cast<double>(now - std::max(state_.last_heard_ns, state_.answered_ns)) * 1e-9;
  const double limit_s = last_tick < 0 ? options_.match_timeout_s : options_.peer_timeout_s;
  if (silent_s > 1.0 && silence_.begin()) {
    const std::string what =
        last_tick < 0 ? "no tecs/SensorFrame from the plant yet" : "the plant has been silent since tick " + std::to_string(last_tick);
    exec::log::warn("{}", what);
    held.unlock();
    status_.write(last_tick, dds::NodeState::waiting, what);
    held.lock();
    silent_since_tick_ = last_tick;
  }
  if (silent_s > limit_s) {
    const std::string what =
        last_tick < 0 ? fmt::format("no tecs/SensorFrame from the plant within {:g} s", limit_s)
                      : "lost the plant: silent since tick " + std::to_string(last_tick) + " for " + std::to_string(silent_s) + " s";
    exec::log::error("{}", what);
    status_.write(last_tick, dds::NodeState::failed, what);
    return core::ExitStatus::failed;
  }
  return std::nullopt;
}

}  // namespace tecs::nodes::detail
