#include "tick_node.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "health_report.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/data_listener.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/exec/clock.hpp"
#include "tecs/exec/rate_group.hpp"
#include "tecs/exec/tick_slot.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"

namespace tecs::nodes {

namespace {

constexpr std::int64_t kSecond_ns = 1'000'000'000LL;

// A frame and a guidance sample sized as the scenario sizes them: the mailboxes' storage.
core::SensorFrame frame_prototype(const core::Scenario& sc) {
  core::SensorFrame f;
  f.segments.resize(sc.segments.size());
  f.bodies.resize(sc.bodies.size());
  return f;
}
core::Guidance guidance_prototype(const core::Scenario& sc) {
  core::Guidance g;
  g.reel_feedforward_m_per_s.assign(sc.segments.size(), 0.0);
  return g;
}

// Says an input problem once per episode: the first held tick, then when it clears.
class HoldReport {
 public:
  void held(std::int64_t tick, const std::string& why) {
    ++count_;
    if (!open_) exec::log::warn("tick {}: {}: holding the last command", tick, why);
    open_ = true;
  }
  void ok(std::int64_t tick) {
    if (open_) exec::log::warn("tick {}: inputs good again after {} held ticks", tick, count_);
    open_ = false;
    count_ = 0;
  }

 private:
  bool open_ = false;
  std::int64_t count_ = 0;
};

class TickNode {
 public:
  TickNode(const TickNodeLaw& law, const NodeOptions& opt, const core::Scenario& sc, const dds::Domain& domain)
      : law_(law),
        opt_(opt),
        period_ns_(core::control_timing(sc.simulation).control_period_ns),
        run_ticks_(core::control_timing(sc.simulation).ticks),
        run_control_(domain),
        status_(domain, law.node),
        sensors_slot_(frame_prototype(sc)),
        guidance_slot_(guidance_prototype(sc)),
        sensors_(frame_prototype(sc)),
        guidance_(guidance_prototype(sc)),
        report_() {
    if (law.reads_guidance) guidance_reader_.emplace(domain);
  }

  int run(const dds::Domain& domain);

 private:
  // Receive thread.
  void on_frames();
  void on_guidance();
  void on_run_control();
  void fail(const std::string& what);
  // Lockstep: runs every tick whose inputs are in, from next_tick_ on. Takes lock_.
  void run_ready_ticks();
  // One cycle for tick k, lock_ held: compute from the inputs of tick k, or hold.
  void cycle(std::int64_t k, bool realtime);

  int lockstep();
  int realtime();
  // Supervision shared by both modes, on the calling thread, lock_ held: the end of the run,
  // errors, a silent plant, heartbeats and health. Returns an exit status when the node stops.
  std::optional<int> supervise(std::unique_lock<std::mutex>& held);
  void publish_health(std::int64_t tick);
  bool guidance_needed(std::int64_t k) const { return law_.reads_guidance && law_.needs_guidance(k); }
  bool inputs_in(std::int64_t k) const { return sensors_slot_.has(k) && (!guidance_needed(k) || guidance_slot_.has(k)); }

  const TickNodeLaw& law_;
  const NodeOptions& opt_;
  const std::int64_t period_ns_;
  const std::int64_t run_ticks_;  // the run's ticks 0 .. N-1; the plant's frame of tick N (its final state) is not answered
  std::optional<dds::Reader<tecs_msg_SensorFrame>> frames_;  // made once the output has a reader
  std::optional<dds::Reader<tecs_msg_Guidance>> guidance_reader_;
  dds::Reader<tecs_msg_RunControl> run_control_;
  dds::StatusWriter status_;
  std::optional<dds::HealthWriter> health_writer_;
  exec::TickSlot<core::SensorFrame> sensors_slot_;
  exec::TickSlot<core::Guidance> guidance_slot_;

  std::mutex lock_;  // the law, the cycle state and the run state below
  std::condition_variable changed_;
  std::condition_variable input_arrived_;  // real time: a cycle waits in its input window
  core::SensorFrame sensors_;              // the cycle's copies of its inputs
  core::Guidance guidance_;
  exec::RateGroupHealth lockstep_health_;
  exec::RateGroup* rate_group_ = nullptr;  // real time
  HoldReport report_;
  std::optional<dds::TimeMode> mode_;
  std::int64_t next_tick_ = -1;        // lockstep: the tick to answer next (-1: the first frame's)
  std::int64_t last_tick_ = -1;        // the newest frame's tick
  std::int64_t last_heard_ns_ = 0;     // when it came
  bool guidance_lost_ = false;         // lockstep: guidance gone for the peer timeout; ticks hold without waiting
  std::int64_t waiting_since_ns_ = 0;  // lockstep: since when next_tick_'s frame waits for guidance
  bool reported_guidance_wait_ = false;
  bool reported_silence_ = false;
  std::int64_t reported_tick_ = -1;
  std::int64_t last_status_ns_ = 0;
  bool finished_ = false;
  std::string finish_message_;
  std::optional<std::string> error_;
};

exec::RateGroupHealth& health_of(exec::RateGroup* rg, exec::RateGroupHealth& lockstep) { return rg ? rg->health() : lockstep; }

void TickNode::fail(const std::string& what) {
  std::lock_guard<std::mutex> hold(lock_);
  if (!error_) error_ = what;
  changed_.notify_one();
}

void TickNode::on_frames() {
  const std::int64_t now = exec::monotonic_ns();
  frames_->take([&](const tecs_msg_SensorFrame& m) {
    // Frames before the tick it starts on are heard (the plant is there) but not kept.
    const bool first_kept = m.stamp.tick >= law_.from_tick && sensors_slot_.newest_tick() < 0;
    if (m.stamp.tick >= law_.from_tick) sensors_slot_.put(m.stamp.tick, now, [&](core::SensorFrame& f) { dds::from_msg(m, f); });
    std::lock_guard<std::mutex> hold(lock_);
    // A real-time node anchors on its first kept frame. Only then: a notify with the supervisor
    // waiting is a wake-up of its thread, every tick (it cost 28 us a lockstep tick).
    if (first_kept) changed_.notify_one();
    if (m.stamp.tick > last_tick_) last_tick_ = m.stamp.tick;
    last_heard_ns_ = now;
    input_arrived_.notify_one();
  });
  if (mode_ == dds::TimeMode::lockstep) run_ready_ticks();
}

void TickNode::on_guidance() {
  const std::int64_t now = exec::monotonic_ns();
  guidance_reader_->take(
      [&](const tecs_msg_Guidance& m) { guidance_slot_.put(m.stamp.tick, now, [&](core::Guidance& g) { dds::from_msg(m, g); }); });
  {
    std::lock_guard<std::mutex> hold(lock_);  // orders the put before a waiter's check
  }
  input_arrived_.notify_one();
  if (mode_ == dds::TimeMode::lockstep) run_ready_ticks();
}

void TickNode::on_run_control() {
  run_control_.take([&](const tecs_msg_RunControl& r) {
    std::lock_guard<std::mutex> hold(lock_);
    if (!mode_) mode_ = static_cast<dds::TimeMode>(r.mode);
    if (r.final_tick && !finished_) {
      finished_ = true;
      finish_message_ = std::string("the plant's run ended at tick ") + std::to_string(r.stamp.tick) +
                        (r.message && *r.message ? std::string(": ") + r.message : std::string());
    }
    changed_.notify_one();
  });
}

void TickNode::run_ready_ticks() {
  std::lock_guard<std::mutex> hold(lock_);
  if (finished_ || error_ || exec::stop_requested()) return;
  try {
    for (;;) {
      // From the oldest frame in the mailbox: a node that joins a running stack (swapped in,
      // respawned) takes the sensors' history in, and answers its last few ticks too, so that the
      // tick the others wait on (the plant for a command, the controller for the guidance planned
      // from the frame before) is among them; answers to ticks passed are ignored.
      if (next_tick_ < 0) next_tick_ = sensors_slot_.oldest_tick();
      if (next_tick_ >= 0 && !sensors_slot_.has(next_tick_) && sensors_slot_.newest_tick() > next_tick_) {
        next_tick_ = std::max(next_tick_ + 1, sensors_slot_.oldest_tick());
        continue;
      }
      const std::int64_t k = next_tick_;
      if (k < 0 || !sensors_slot_.has(k) || k >= run_ticks_) return;
      if (guidance_needed(k) && !guidance_slot_.has(k) && guidance_slot_.oldest_tick() > k) {
        ++next_tick_;  // a tick passed before this node joined: its guidance is gone from the history
        continue;
      }
      if (guidance_needed(k) && !guidance_lost_ && !guidance_slot_.has(k)) {
        if (waiting_since_ns_ == 0) waiting_since_ns_ = exec::monotonic_ns();
        return;
      }
      cycle(k, false);
      ++next_tick_;
      waiting_since_ns_ = 0;
      reported_guidance_wait_ = false;
    }
  } catch (const std::exception& e) {  // a write failed: DDS itself
    error_ = e.what();
    changed_.notify_one();
  }
}

void TickNode::cycle(std::int64_t k, bool realtime) {
  if (k >= run_ticks_) return;  // the final state's frame: no command, no guidance follows it
  exec::RateGroupHealth& h = health_of(rate_group_, lockstep_health_);
  const std::int64_t start = exec::monotonic_ns();
  if (law_.idle) law_.idle();
  const std::int64_t time_ns = k * period_ns_;
  exec::log::set_sim_time(k, time_ns);
  const bool need_guidance = guidance_needed(k);
  if (!sensors_slot_.copy(k, sensors_)) {
    // Real time only: lockstep runs a tick when its frame is in.
    ++h.late_inputs;
    ++h.held_commands;
    report_.held(k, "no tecs/SensorFrame of tick " + std::to_string(k) + " at the cycle (newest: tick " +
                        std::to_string(sensors_slot_.newest_tick()) + ")");
    law_.hold(k, time_ns);
  } else if (need_guidance && !guidance_slot_.copy(k, guidance_)) {
    ++h.late_inputs;
    ++h.held_commands;
    report_.held(k, "no tecs/Guidance of tick " + std::to_string(k) + (realtime ? " at the cycle" : " (the planner is lost)") +
                        " (newest: tick " + std::to_string(guidance_slot_.newest_tick()) + ")");
    law_.hold(k, time_ns);
  } else {
    try {
      law_.compute(sensors_, need_guidance ? &guidance_ : nullptr);
      report_.ok(k);
    } catch (const controllers::ControlError& e) {
      ++h.refused_inputs;
      ++h.held_commands;
      report_.held(k, std::string("input refused: ") + e.what());
      law_.hold(k, time_ns);
    }
  }
  if (!realtime) exec::count_cycle(h, start, exec::monotonic_ns());
}

void TickNode::publish_health(std::int64_t tick) {
  if (!health_writer_) return;
  health_writer_->write(tick, std::max<std::int64_t>(tick, 0) * period_ns_, health_of(rate_group_, lockstep_health_));
}

std::optional<int> TickNode::supervise(std::unique_lock<std::mutex>& held) {
  if (error_) {
    exec::log::error("{}", *error_);
    status_.write(last_tick_, dds::NodeState::failed, *error_);
    return 1;
  }
  if (finished_) {
    status_.write(last_tick_, dds::NodeState::finished, finish_message_);
    return 0;
  }
  if (exec::stop_requested()) {
    status_.write(last_tick_, dds::NodeState::finished, "stopped by a signal");
    return 2;
  }
  const std::int64_t now = exec::monotonic_ns();
  const std::int64_t last_tick = last_tick_;
  if (reported_silence_ && last_tick != reported_tick_) {
    exec::log::warn("the plant is back at tick {}", last_tick);
    reported_silence_ = false;
  }
  const double silent_s = static_cast<double>(now - last_heard_ns_) * 1e-9;
  const double limit_s = last_tick < 0 ? opt_.match_timeout_s : opt_.peer_timeout_s;
  if (silent_s > 1.0 && !reported_silence_) {
    const std::string what =
        last_tick < 0 ? "no tecs/SensorFrame from the plant yet" : "the plant has been silent since tick " + std::to_string(last_tick);
    exec::log::warn("{}", what);
    held.unlock();
    status_.write(last_tick, dds::NodeState::waiting, what);
    held.lock();
    reported_silence_ = true;
    reported_tick_ = last_tick;
  }
  if (silent_s > limit_s) {
    const std::string what =
        last_tick < 0 ? "no tecs/SensorFrame from the plant within " + std::to_string(limit_s) + " s"
                      : "lost the plant: silent since tick " + std::to_string(last_tick) + " for " + std::to_string(silent_s) + " s";
    exec::log::error("{}", what);
    status_.write(last_tick, dds::NodeState::failed, what);
    return 1;
  }
  if (last_tick >= 0 && (last_status_ns_ == 0 || now - last_status_ns_ > kSecond_ns)) {
    held.unlock();
    status_.write(last_tick, dds::NodeState::running, guidance_lost_ ? "holding: tecs/Guidance lost" : "");
    held.lock();
    publish_health(last_tick);
    last_status_ns_ = now;
  }
  return std::nullopt;
}

int TickNode::lockstep() {
  std::unique_lock<std::mutex> held(lock_);
  for (;;) {
    changed_.wait_for(held, std::chrono::milliseconds(100));
    if (auto status = supervise(held)) return *status;
    if (law_.idle) law_.idle();
    // Guidance the cycle waits for: said after 1 s; after the peer timeout the planner is lost
    // and the ticks hold from then on, without waiting, until guidance comes again.
    const std::int64_t now = exec::monotonic_ns();
    if (guidance_lost_ && guidance_slot_.newest_tick() >= next_tick_) {
      exec::log::warn("tecs/Guidance is back at tick {}", guidance_slot_.newest_tick());
      guidance_lost_ = false;
    }
    if (waiting_since_ns_ == 0 || guidance_lost_) continue;
    const double waited_s = static_cast<double>(now - waiting_since_ns_) * 1e-9;
    if (waited_s > 1.0 && !reported_guidance_wait_) {
      exec::log::warn("waiting for tecs/Guidance of tick {} (the crawler planner)", next_tick_);
      reported_guidance_wait_ = true;
    }
    if (waited_s > opt_.peer_timeout_s) {
      exec::log::error("lost the crawler planner: no tecs/Guidance of tick {} within {} s", next_tick_, opt_.peer_timeout_s);
      guidance_lost_ = true;
      waiting_since_ns_ = 0;
      held.unlock();
      run_ready_ticks();
      held.lock();
    }
  }
}

int TickNode::realtime() {
  // The first frame anchors the schedule.
  std::unique_lock<std::mutex> held(lock_);
  while (sensors_slot_.newest_tick() < 0) {
    changed_.wait_for(held, std::chrono::milliseconds(10));
    if (auto status = supervise(held)) return *status;
  }
  const std::int64_t phase_ns = period_ns_ / 4;
  std::int64_t k = sensors_slot_.newest_tick();
  exec::RateGroup rg(period_ns_, sensors_slot_.arrival_ns(k) - k * period_ns_ + phase_ns);
  rate_group_ = &rg;
  held.unlock();
  int exit_status = 0;
  for (;;) {
    if (!rg.wait_for_cycle(k, exec::stop_flag())) {
      held.lock();
      exit_status = supervise(held).value_or(2);
      break;
    }
    held.lock();
    if (auto status = supervise(held)) {
      exit_status = *status;
      break;
    }
    // The tick's inputs, waited for until the end of its input window, half a period after the
    // cycle's deadline: a plant a little late costs no command (docs/dds.md, real time).
    const std::chrono::steady_clock::time_point window_end{std::chrono::nanoseconds(rg.deadline_ns(k) + period_ns_ / 2)};
    input_arrived_.wait_until(held, window_end, [&] { return inputs_in(k) || finished_ || error_ || exec::stop_requested(); });
    try {
      cycle(k, true);
    } catch (const std::exception& e) {  // a write failed: DDS itself
      error_ = e.what();
    }
    held.unlock();
    rg.cycle_done(k);
    // The earliest arrival so far anchors the schedule.
    const std::int64_t arrival = sensors_slot_.arrival_ns(k);
    if (arrival > 0 && arrival - k * period_ns_ + phase_ns < rg.origin_ns()) rg.set_origin(arrival - k * period_ns_ + phase_ns);
    // Fallen behind: run the cycle now due, the ones skipped counted as slips.
    const std::int64_t due = rg.current_cycle(exec::monotonic_ns());
    if (due > k + 1) rg.health().slips += due - (k + 1);
    k = std::max(k + 1, due);
  }
  rate_group_ = nullptr;
  nlohmann::json report = health_json(law_.node, "realtime", period_ns_, rg.health(), &rg.period_errors());
  if (law_.output_retransmitted_bytes) report["retransmitted_bytes"] = law_.output_retransmitted_bytes();
  held.unlock();
  publish_health(last_tick_);
  write_health_report(opt_.health_report, report);
  return exit_status;
}

int TickNode::run(const dds::Domain& domain) {
  const exec::StopOnSignal stop_on_signal;
  last_heard_ns_ = exec::monotonic_ns();
  auto on_error = [this](const std::string& what) { fail("taking a sample: " + what); };
  dds::DataListener control_listener(
      run_control_.handle(), [this] { on_run_control(); }, on_error);
  on_run_control();
  status_.write(-1, dds::NodeState::ready, "waiting for the plant");
  // The run's time mode comes with its run control, before its first tick.
  {
    std::unique_lock<std::mutex> held(lock_);
    const std::int64_t deadline = exec::monotonic_ns() + static_cast<std::int64_t>(opt_.match_timeout_s * 1e9);
    while (!mode_ && !exec::stop_requested()) {
      changed_.wait_for(held, std::chrono::milliseconds(10));
      if (exec::monotonic_ns() > deadline) {
        const std::string what = "no tecs/RunControl from the plant within " + std::to_string(opt_.match_timeout_s) + " s";
        exec::log::error("{}", what);
        status_.write(-1, dds::NodeState::failed, what);
        return 1;
      }
    }
    if (exec::stop_requested()) return 2;
  }
  health_writer_.emplace(domain, law_.node, *mode_, period_ns_);
  std::optional<dds::DataListener> guidance_listener;
  if (guidance_reader_)
    guidance_listener.emplace(
        guidance_reader_->handle(), [this] { on_guidance(); }, on_error);
  if (guidance_reader_) on_guidance();
  // Someone to receive the first output, before the first input.
  {
    const std::int64_t deadline = exec::monotonic_ns() + static_cast<std::int64_t>(opt_.match_timeout_s * 1e9);
    while (law_.output_readers && law_.output_readers() == 0) {
      if (exec::stop_requested()) return 2;
      if (exec::monotonic_ns() > deadline) {
        const std::string what = "no reader of its output within " + std::to_string(opt_.match_timeout_s) + " s";
        exec::log::error("{}", what);
        status_.write(-1, dds::NodeState::failed, what);
        return 1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  frames_.emplace(domain);
  dds::DataListener frame_listener(
      frames_->handle(), [this] { on_frames(); }, on_error);
  on_frames();  // what arrived before the listener was attached
  int status = 0;
  if (*mode_ == dds::TimeMode::realtime) {
    status = realtime();
  } else {
    status = lockstep();
    nlohmann::json report;
    {
      std::lock_guard<std::mutex> hold(lock_);
      finished_ = true;  // a listener still running returns at once
      report = health_json(law_.node, "lockstep", period_ns_, lockstep_health_, nullptr);
    }
    if (law_.output_retransmitted_bytes) report["retransmitted_bytes"] = law_.output_retransmitted_bytes();
    publish_health(last_tick_);
    write_health_report(opt_.health_report, report);
  }
  {
    std::lock_guard<std::mutex> hold(lock_);
    finished_ = true;
  }
  return status;
}  // the listeners detach here, after any call in progress has returned

}  // namespace

int run_tick_node(const TickNodeLaw& law, const NodeOptions& options, const core::Scenario& scenario, const dds::Domain& domain) {
  TickNode node(law, options, scenario, domain);
  return node.run(domain);
}

}  // namespace tecs::nodes
