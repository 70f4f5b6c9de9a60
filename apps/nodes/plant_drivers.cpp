#include "plant_drivers.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>

#include <sys/prctl.h>

#include "deadline_wait.hpp"
#include "node_options.hpp"

namespace tecs::nodes {

namespace {

// What the receive thread (running the ticks) and the supervising thread share, under lock.
struct LockstepState {
  std::mutex lock;
  std::condition_variable changed;  // the run ended (last tick done, or an error)
  bool stopping = false;            // the supervisor has ended the run: run no more ticks
  bool done = false;
  std::optional<std::string> error;
  std::int64_t cycle_start_ns = 0;  // when the current tick's telemetry went out
};

// Lockstep with no command source at all (no reel controller, no crawler): nothing answers a
// tick, so the main thread runs the ticks back to back, open loop.
std::string run_open_loop(const DriverContext& c) {
  try {
    while (!c.cycle.done()) {
      if (*c.stop) return "interrupted at tick " + std::to_string(c.cycle.tick());
      const std::int64_t cycle_start = monotonic_ns();
      c.cycle.publish(false);
      c.cycle.advance({}, cycle_start, 0);
    }
  } catch (const std::exception& e) {
    std::cerr << "tecs-plant: error: " << e.what() << "\n";
    return std::string("failed: ") + e.what();
  }
  return "completed";
}

// Who has not answered the tick the plant waits on, and whether DDS says it is gone.
struct Missing {
  std::string peer;
  bool gone = false;
};
Missing missing_peer(const DriverContext& c, const CommandInbox::Commands& in) {
  Missing m;
  m.peer = (c.want_reel && !in.reel) ? "reel-controller" : "crawler";
  m.gone = (m.peer == "reel-controller" ? c.reel_commands.matched_writers() : c.crawler_commands.matched_writers()) == 0;
  return m;
}

}  // namespace

std::string run_lockstep(const DriverContext& c) {
  if (!c.want_reel && !c.want_crawler) return run_open_loop(c);
  LockstepState state;
  std::optional<CommandInbox> inbox;
  // On DDS's receive thread, when the last command of the current tick has come in.
  auto on_complete = [&](const CommandInbox::Commands& in) {
    std::lock_guard<std::mutex> hold(state.lock);
    if (state.stopping || state.done || state.error) return;
    try {
      c.cycle.advance(in, state.cycle_start_ns, 0);
      if (c.cycle.done()) {
        state.done = true;
        state.changed.notify_one();
        return;
      }
      state.cycle_start_ns = monotonic_ns();
      inbox->expect(c.cycle.tick());
      c.cycle.publish(false);
    } catch (const std::exception& e) {
      state.error = e.what();
      state.changed.notify_one();
    }
  };
  inbox.emplace(c.reel_commands, c.crawler_commands, c.want_reel, c.want_crawler, on_complete);

  std::string result = "completed";
  {
    std::unique_lock<std::mutex> held(state.lock);
    try {
      state.cycle_start_ns = monotonic_ns();
      inbox->expect(c.cycle.tick());
      c.cycle.publish(false);
      std::int64_t watched_tick = c.cycle.tick();
      std::int64_t watched_since = monotonic_ns();
      bool reported = false;
      while (!state.done) {
        state.changed.wait_for(held, std::chrono::milliseconds(50));
        if (!state.error) {
          if (auto e = inbox->error()) state.error = *e;
        }
        if (state.error) {
          result = "failed: " + *state.error;
          break;
        }
        if (state.done) break;
        if (*c.stop) {
          result = "interrupted at tick " + std::to_string(c.cycle.tick());
          break;
        }
        const std::int64_t now = monotonic_ns();
        if (c.cycle.tick() != watched_tick) {
          if (reported) std::cerr << "tecs-plant: commands for tick " << watched_tick << " arrived; running again\n";
          watched_tick = c.cycle.tick();
          watched_since = now;
          reported = false;
          continue;
        }
        // The same tick for 50 ms or more: who has not answered?
        const Missing m = missing_peer(c, inbox->arrived());
        const double waited_s = static_cast<double>(now - watched_since) * 1e-9;
        if ((m.gone || waited_s > 1.0) && !reported) {
          const std::string what = "waiting for " + m.peer + " since tick " + std::to_string(watched_tick) +
                                   (m.gone ? ": the peer is gone (waiting for a replacement)" : "");
          std::cerr << "tecs-plant: " << what << "\n";
          // Said with the lock released: the peer's answer may be waiting for it.
          held.unlock();
          c.status.write(watched_tick, dds::NodeState::waiting, what);
          held.lock();
          reported = true;
        }
        if (waited_s > c.peer_timeout_s) {
          result = "failed: lost peer " + m.peer + ": no command for tick " + std::to_string(watched_tick) + " within " +
                   std::to_string(c.peer_timeout_s) + " s";
          break;
        }
      }
    } catch (const std::exception& e) {  // the first publish, a DDS status call
      result = std::string("failed: ") + e.what();
    }
    if (!held.owns_lock()) held.lock();
    state.stopping = true;  // a callback waiting for the lock returns at once
  }
  inbox->detach();  // outside the lock: a callback in progress may need it to return
  if (result.rfind("failed: ", 0) == 0) std::cerr << "tecs-plant: error: " << result.substr(8) << "\n";
  return result;
}

std::string run_realtime(const DriverContext& c, PeriodErrorHistogram& period_errors_ns) {
  // The kernel may defer a timer of an ordinary thread by its timer slack (50 us by default) to
  // batch wake-ups; the rate group wants its deadline, so it asks for the least (1 ns).
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  CommandInbox inbox(c.reel_commands, c.crawler_commands, c.want_reel, c.want_crawler);
  const std::int64_t spin_ns = spin_window_ns(c.control_period_ns);
  try {
    while (!c.cycle.done()) {
      if (*c.stop) return "interrupted at tick " + std::to_string(c.cycle.tick());
      const std::int64_t deadline = c.start_ns + c.cycle.tick() * c.control_period_ns;
      wait_until_deadline(deadline, spin_ns, c.stop);
      const std::int64_t cycle_start = monotonic_ns();
      c.cycle.set_period_error(cycle_start - deadline);
      period_errors_ns.add(cycle_start - deadline);
      inbox.expect(c.cycle.tick());
      c.cycle.publish(false);
      // The commands answering this tick, until 90 % of the period has gone.
      const std::int64_t answer_by = deadline + c.control_period_ns - c.control_period_ns / 10;
      const CommandInbox::Commands in = inbox.wait_until(answer_by);
      if (auto e = inbox.error()) throw std::runtime_error(*e);
      if (*c.stop) return "interrupted at tick " + std::to_string(c.cycle.tick());
      c.cycle.advance(in, cycle_start, deadline + c.control_period_ns);
    }
  } catch (const std::exception& e) {
    std::cerr << "tecs-plant: error: " << e.what() << "\n";
    return std::string("failed: ") + e.what();
  }
  return "completed";
}

}  // namespace tecs::nodes
