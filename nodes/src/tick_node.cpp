#include "tecs/nodes/tick_node.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "tecs/core/timing.hpp"
#include "tecs/dds/data_listener.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/exec/clock.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/nodes/health_report.hpp"
#include "tecs/nodes/peer_wait.hpp"
#include "tick_node_impl.hpp"

namespace tecs::nodes::detail {

TickNode::TickNode(TickLaw& law, const NodeOutput& output, const TickNodeSpec& spec, const NodeOptions& opt, const core::Scenario& sc,
                   const dds::Domain& domain)
    : law_(law),
      output_(output),
      spec_(spec),
      opt_(opt),
      period_ns_(core::control_timing(sc.simulation).control_period_ns),
      inputs_(sc, spec, law),
      cycle_(law, inputs_, period_ns_, core::control_timing(sc.simulation).ticks),
      run_control_(domain),
      status_(domain, spec.name),
      supervision_(opt, state_, status_) {
  if (spec.reads_guidance) guidance_reader_.emplace(domain);
}

void TickNode::on_frames() {
  const std::int64_t now = exec::monotonic_ns();
  frames_->take([&](const dds::ReceivedFrame& m) {
    // Frames before the tick it starts on are heard (the plant is there) but not kept.
    const bool first_kept = m.tick() >= spec_.from_tick && inputs_.frames.newest_tick() < 0;
    if (m.tick() >= spec_.from_tick) inputs_.frames.put(m.tick(), now, [&](core::SensorFrame& f) { m.decode(f); });
    std::lock_guard<std::mutex> hold(state_.lock);
    // A real-time node anchors on its first kept frame. Only then: a notify with the supervisor
    // waiting is a wake-up of its thread, every tick (it cost 28 us a lockstep tick).
    if (first_kept) state_.changed.notify_one();
    if (m.tick() > state_.last_tick) state_.last_tick = m.tick();
    state_.last_heard_ns = now;
    state_.input_arrived.notify_one();
  });
  if (state_.mode == dds::TimeMode::lockstep) run_ready_ticks();
}

void TickNode::on_guidance() {
  const std::int64_t now = exec::monotonic_ns();
  guidance_reader_->take(
      [&](const dds::ReceivedGuidance& m) { inputs_.guidance.put(m.tick(), now, [&](core::Guidance& g) { m.decode(g); }); });
  {
    std::lock_guard<std::mutex> hold(state_.lock);  // orders the put before a waiter's check
  }
  state_.input_arrived.notify_one();
  if (state_.mode == dds::TimeMode::lockstep) run_ready_ticks();
}

void TickNode::on_run_control() {
  run_control_.take([&](const dds::RunControlSample& r) {
    std::lock_guard<std::mutex> hold(state_.lock);
    if (!state_.mode) state_.mode = r.mode;
    if (r.final_tick && !state_.finished) {
      state_.finished = true;
      state_.finish_message =
          std::string("the plant's run ended at tick ") + std::to_string(r.tick) + (!r.message.empty() ? ": " + r.message : std::string());
    }
    state_.changed.notify_one();
  });
}

// The next tick to answer in lockstep, from next_tick_ on; -1 when none is ready (lock held).
std::int64_t TickNode::next_ready_tick() {
  for (;;) {
    // From the oldest frame in the mailbox: a node that joins a running stack (swapped in,
    // respawned) takes the sensors' history in, and answers its last few ticks too, so that the
    // tick the others wait on (the plant for a command, the controller for the guidance planned
    // from the frame before) is among them; answers to ticks passed are ignored.
    if (next_tick_ < 0) next_tick_ = inputs_.frames.oldest_tick();
    if (next_tick_ >= 0 && !inputs_.frames.has(next_tick_) && inputs_.frames.newest_tick() > next_tick_) {
      next_tick_ = std::max(next_tick_ + 1, inputs_.frames.oldest_tick());
      continue;
    }
    const std::int64_t k = next_tick_;
    if (k < 0 || !inputs_.frames.has(k) || k >= cycle_.run_ticks()) return -1;
    if (inputs_.guidance_needed(k) && !inputs_.guidance.has(k) && inputs_.guidance.oldest_tick() > k) {
      ++next_tick_;  // a tick passed before this node joined: its guidance is gone from the history
      continue;
    }
    if (inputs_.guidance_needed(k) && !guidance_lost_ && !inputs_.guidance.has(k)) {
      if (waiting_since_ns_ == 0) waiting_since_ns_ = exec::monotonic_ns();
      return -1;
    }
    return k;
  }
}

void TickNode::run_ready_ticks() {
  std::lock_guard<std::mutex> hold(state_.lock);
  if (state_.finished || state_.error || exec::stop_requested()) return;
  try {
    for (std::int64_t k = next_ready_tick(); k >= 0; k = next_ready_tick()) {
      cycle_.run(k, false, lockstep_health_);
      ++next_tick_;
      waiting_since_ns_ = 0;
      guidance_wait_.end();
      state_.answered_ns = exec::monotonic_ns();
    }
    state_.owes_answer = waiting_since_ns_ != 0;  // a frame in, its guidance awaited (watch_guidance bounds the wait)
  } catch (const std::exception& e) {             // a write failed: DDS itself
    state_.error = e.what();
    state_.changed.notify_one();
  }
}

// Guidance the cycle waits for: said after 1 s; after the peer timeout the planner is lost and
// the ticks hold from then on, without waiting, until guidance comes again.
void TickNode::watch_guidance(std::unique_lock<std::mutex>& held) {
  if (guidance_lost_ && inputs_.guidance.newest_tick() >= next_tick_) {
    exec::log::warn("tecs/Guidance is back at tick {}", inputs_.guidance.newest_tick());
    guidance_lost_ = false;
  }
  if (waiting_since_ns_ == 0 || guidance_lost_) return;
  const double waited_s = static_cast<double>(exec::monotonic_ns() - waiting_since_ns_) * 1e-9;
  if (waited_s > 1.0 && guidance_wait_.begin()) exec::log::warn("waiting for tecs/Guidance of tick {} (the crawler planner)", next_tick_);
  if (waited_s > opt_.peer_timeout_s) {
    exec::log::error("lost the crawler planner: no tecs/Guidance of tick {} within {} s", next_tick_, opt_.peer_timeout_s);
    guidance_lost_ = true;
    waiting_since_ns_ = 0;
    held.unlock();
    run_ready_ticks();
    held.lock();
  }
}

core::ExitStatus TickNode::lockstep() {
  supervision_.set_health(&*health_writer_, &lockstep_health_, period_ns_);
  core::ExitStatus status = core::ExitStatus::success;
  {
    std::unique_lock<std::mutex> held(state_.lock);
    for (;;) {
      state_.changed.wait_for(held, std::chrono::milliseconds(100));
      if (auto end = supervision_.check(held, guidance_lost_ ? "holding: tecs/Guidance lost" : "")) {
        status = *end;
        break;
      }
      law_.idle();  // maneuver requests between cycles
      watch_guidance(held);
    }
  }
  nlohmann::json report;
  {
    std::lock_guard<std::mutex> hold(state_.lock);
    state_.finished = true;  // a listener still running returns at once
    report = health_json(spec_.name, dds::TimeMode::lockstep, period_ns_, lockstep_health_, nullptr);
  }
  report["retransmitted_bytes"] = output_.retransmitted_bytes();
  supervision_.publish_health(state_.last_tick);
  if (!write_health_report(opt_.health_report, report) && status == core::ExitStatus::success) return core::ExitStatus::lost_data;
  return status;
}

// The run's time mode comes with its run control, before its first tick.
std::optional<core::ExitStatus> TickNode::wait_for_run_control() {
  std::unique_lock<std::mutex> held(state_.lock);
  const std::int64_t deadline = exec::monotonic_ns() + static_cast<std::int64_t>(opt_.match_timeout_s * 1e9);
  while (!state_.mode && !exec::stop_requested()) {
    state_.changed.wait_for(held, std::chrono::milliseconds(10));
    if (exec::monotonic_ns() > deadline) {
      const std::string what = "no tecs/RunControl from the plant within " + std::to_string(opt_.match_timeout_s) + " s";
      exec::log::error("{}", what);
      status_.write(-1, dds::NodeState::failed, what);
      return core::ExitStatus::failed;
    }
  }
  if (exec::stop_requested()) return core::ExitStatus::stopped;
  return std::nullopt;
}

// Someone to receive the first output, before the first input.
std::optional<core::ExitStatus> TickNode::wait_for_output_reader() {
  const PeerWait wait = wait_for_peers([&] { return output_.matched_readers() == 0 ? std::string(" a reader of its output") : ""; },
                                       opt_.match_timeout_s, std::chrono::milliseconds(2));
  if (wait == PeerWait::stopped) return core::ExitStatus::stopped;
  if (wait == PeerWait::timed_out) {
    const std::string what = "no reader of its output within " + std::to_string(opt_.match_timeout_s) + " s";
    exec::log::error("{}", what);
    status_.write(-1, dds::NodeState::failed, what);
    return core::ExitStatus::failed;
  }
  return std::nullopt;
}

core::ExitStatus TickNode::run(const dds::Domain& domain) {
  const exec::StopOnSignal stop_on_signal;
  state_.last_heard_ns = exec::monotonic_ns();
  auto on_error = [this](const std::string& what) { state_.fail("taking a sample: " + what); };
  dds::DataListener control_listener(
      run_control_.handle(), [this] { on_run_control(); }, on_error);
  on_run_control();
  status_.write(-1, dds::NodeState::ready, "waiting for the plant");
  if (auto end = wait_for_run_control()) return *end;
  health_writer_.emplace(domain, spec_.name, *state_.mode, period_ns_);
  std::optional<dds::DataListener> guidance_listener;
  if (guidance_reader_)
    guidance_listener.emplace(
        guidance_reader_->handle(), [this] { on_guidance(); }, on_error);
  if (guidance_reader_) on_guidance();
  if (auto end = wait_for_output_reader()) return *end;
  frames_.emplace(domain);
  dds::DataListener frame_listener(
      frames_->handle(), [this] { on_frames(); }, on_error);
  on_frames();  // what arrived before the listener was attached
  const core::ExitStatus status = *state_.mode == dds::TimeMode::realtime ? realtime() : lockstep();
  {
    std::lock_guard<std::mutex> hold(state_.lock);
    state_.finished = true;
    cycle_.deactivate();
  }
  return status;
}  // the listeners detach here, after any call in progress has returned

}  // namespace tecs::nodes::detail

namespace tecs::nodes {

core::ExitStatus run_tick_node(TickLaw& law, const NodeOutput& output, const TickNodeSpec& spec, const NodeOptions& options,
                               const core::Scenario& scenario, const dds::Domain& domain) {
  detail::TickNode node(law, output, spec, options, scenario, domain);
  return node.run(domain);
}

}  // namespace tecs::nodes
