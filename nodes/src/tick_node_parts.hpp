#pragma once
// The node runtime's parts (tick_node.hpp), each an idea of its own: the state the threads
// share (TickNodeState), the inputs' mailboxes (TickInputs), a condition said once per episode
// (Episode, HoldReport), one cycle's rules (TickCycle), the supervision of the plant and the
// node's heartbeat (Supervision). Internal to tecs::nodes.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "tecs/core/run_result.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/exec/rate_group.hpp"
#include "tecs/exec/tick_slot.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/tick_law.hpp"

namespace tecs::nodes::detail {

//! What the receive thread and the calling thread share, under `lock`.
struct TickNodeState {
  std::mutex lock;                        // the law, the cycle state and the run state below
  std::condition_variable changed;        // run control, the first kept frame, an error
  std::condition_variable input_arrived;  // real time: a cycle waits in its input window
  std::optional<dds::TimeMode> mode;
  std::int64_t last_tick = -1;     // the newest frame's tick
  std::int64_t last_heard_ns = 0;  // when it came
  // Lockstep: the node owes the plant an answer (a frame in, its guidance awaited: that wait,
  // bounded by the peer timeout, is in charge; the plant waits for this node and is not
  // silent), and when it last answered (the plant's silence counts from then too).
  bool owes_answer = false;
  std::int64_t answered_ns = 0;
  bool finished = false;
  std::string finish_message;
  std::optional<std::string> error;

  void fail(const std::string& what) {
    std::lock_guard<std::mutex> hold(lock);
    if (!error) error = what;
    changed.notify_one();
  }
};

//! A condition said once per episode: when it starts, and (if asked) when it clears.
class Episode {
 public:
  //! True on the episode's first report (it opens).
  bool begin() {
    if (open_) return false;
    open_ = true;
    return true;
  }
  //! True when an episode was open (it closes).
  bool end() {
    if (!open_) return false;
    open_ = false;
    return true;
  }
  bool open() const { return open_; }

 private:
  bool open_ = false;
};

//! Says an input problem once per episode: the first held tick, then when it clears.
class HoldReport {
 public:
  void held(std::int64_t tick, const std::string& why);
  void ok(std::int64_t tick);

 private:
  Episode episode_;
  std::int64_t count_ = 0;
};

//! The node's inputs by tick, in mailboxes sized as the scenario sizes them (exec::TickSlot),
//! and the cycle's copies of them.
struct TickInputs {
  TickInputs(const core::Scenario& scenario, const TickNodeSpec& spec, const TickLaw& law);
  bool guidance_needed(std::int64_t k) const { return spec.reads_guidance && law.needs_guidance(k); }
  bool in(std::int64_t k) const { return frames.has(k) && (!guidance_needed(k) || guidance.has(k)); }

  const TickNodeSpec& spec;
  const TickLaw& law;
  exec::TickSlot<core::SensorFrame> frames;
  exec::TickSlot<core::Guidance> guidance;
  core::SensorFrame frame;  // the cycle's copies
  core::Guidance guidance_copy;
};

//! One cycle: the law computes tick k's output from the inputs of tick k, or holds.
class TickCycle {
 public:
  TickCycle(TickLaw& law, TickInputs& inputs, std::int64_t period_ns, std::int64_t run_ticks)
      : law_(law), inputs_(inputs), period_ns_(period_ns), run_ticks_(run_ticks) {}
  //! Lock held. realtime: its rate group times it (else it is counted here).
  void run(std::int64_t k, bool realtime, exec::RateGroupHealth& health);
  //! The run's ticks 0 .. N-1; the plant's frame of tick N (its final state) is not answered.
  std::int64_t run_ticks() const { return run_ticks_; }
  void deactivate() { law_.deactivate(); }

 private:
  void hold(std::int64_t k, std::int64_t time_ns, exec::RateGroupHealth& health, const std::string& why, bool late);

  TickLaw& law_;
  TickInputs& inputs_;
  const std::int64_t period_ns_;
  const std::int64_t run_ticks_;
  HoldReport report_;
  bool activated_ = false;
};

//! The end of the run, a silent plant, heartbeats and health, on the calling thread.
class Supervision {
 public:
  Supervision(const NodeOptions& options, TickNodeState& state, const dds::StatusWriter& status)
      : options_(options), state_(state), status_(status) {}
  //! Lock held (released while it writes). Returns an exit status when the node stops.
  //! holding: the heartbeat's note ("" when all is well).
  std::optional<core::ExitStatus> check(std::unique_lock<std::mutex>& held, const std::string& holding);
  //! The rate group's health to publish from now on (none before the mode is known).
  void set_health(const dds::HealthWriter* writer, const exec::RateGroupHealth* health, std::int64_t period_ns) {
    health_writer_ = writer;
    health_ = health;
    period_ns_ = period_ns;
  }
  void publish_health(std::int64_t tick) const;

 private:
  std::optional<core::ExitStatus> check_silence(std::unique_lock<std::mutex>& held, std::int64_t now);

  const NodeOptions& options_;
  TickNodeState& state_;
  const dds::StatusWriter& status_;
  const dds::HealthWriter* health_writer_ = nullptr;
  const exec::RateGroupHealth* health_ = nullptr;
  std::int64_t period_ns_ = 0;
  Episode silence_;
  std::int64_t silent_since_tick_ = -1;
  std::int64_t last_status_ns_ = 0;
};

}  // namespace tecs::nodes::detail
