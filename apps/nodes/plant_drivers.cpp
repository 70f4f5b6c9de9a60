#include "plant_drivers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/rate_group.hpp"
#include "tecs/exec/log.hpp"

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

// Lockstep with no command source (no reel controller): nothing answers a tick, so the main
// thread runs the ticks back to back, open loop, every drive stopped.
std::string run_open_loop(const DriverContext& c) {
  core::ActuatorCommand stopped;
  stopped.reel_rate_m_per_s.assign(c.segment_count, 0.0);
  try {
    while (!c.cycle.done()) {
      if (*c.stop) return "interrupted at tick " + std::to_string(c.cycle.tick());
      const std::int64_t cycle_start = exec::monotonic_ns();
      c.cycle.publish();
      c.cycle.advance(&stopped, cycle_start, 0);
    }
  } catch (const std::exception& e) {
    exec::log::error("{}", e.what());
    return std::string("failed: ") + e.what();
  }
  return "completed";
}

}  // namespace

std::string run_lockstep(const DriverContext& c) {
  if (!c.want_commands) return run_open_loop(c);
  LockstepState state;
  std::optional<CommandInbox> inbox;
  // Before tick k's sensors go out: a handover due from tick k on.
  auto begin_tick = [&](std::int64_t k) {
    if (auto to = c.authority.due_at(k)) inbox->set_active(*to);
    inbox->expect(k);
  };
  // On DDS's receive thread, when the active source's command of the current tick has come in
  // (or on the supervisor's, when it hands the tick to another source whose command is in).
  auto on_complete = [&](const core::ActuatorCommand& command) {
    std::lock_guard<std::mutex> hold(state.lock);
    if (state.stopping || state.done || state.error) return;
    try {
      c.authority.answered();
      c.cycle.advance(&command, state.cycle_start_ns, 0);
      if (c.cycle.done()) {
        state.done = true;
        state.changed.notify_one();
        return;
      }
      state.cycle_start_ns = exec::monotonic_ns();
      begin_tick(c.cycle.tick());
      c.cycle.publish();
    } catch (const std::exception& e) {
      state.error = e.what();
      state.changed.notify_one();
    }
  };
  inbox.emplace(c.commands, c.segment_count, c.authority.active(), on_complete);
  inbox->wait_from_the_start_for(c.authority.standbys());  // a standby computes every tick from tick 0

  std::string result = "completed";
  {
    std::unique_lock<std::mutex> held(state.lock);
    try {
      state.cycle_start_ns = exec::monotonic_ns();
      begin_tick(c.cycle.tick());
      c.cycle.publish();
      std::int64_t watched_tick = c.cycle.tick();
      std::int64_t watched_since = exec::monotonic_ns();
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
        const std::int64_t now = exec::monotonic_ns();
        if (c.cycle.tick() != watched_tick) {
          if (reported) exec::log::warn("commands for tick {} arrived; running again", watched_tick);
          watched_tick = c.cycle.tick();
          watched_since = now;
          reported = false;
          continue;
        }
        // The same tick for 50 ms or more: is the active source there, does another take over?
        const std::string active = c.authority.active();
        const bool gone = !inbox->source_alive(active) || c.commands.matched_writers() == 0;
        const double waited_s = static_cast<double>(now - watched_since) * 1e-9;
        const std::vector<std::string> answered = inbox->answered();
        std::string to;
        std::string reason;
        if (gone) {
          to = c.authority.failover_candidate(answered);
          reason = "failover";
        } else if (c.authority.awaiting_first_answer() && waited_s > c.handover_timeout_s &&
                   std::find(answered.begin(), answered.end(), c.authority.previous()) != answered.end()) {
          exec::log::warn("tick {}: {} has not answered within {} s of its handover: staying with {}", watched_tick, active,
                          std::to_string(c.handover_timeout_s), c.authority.previous());
          to = c.authority.previous();
          reason = "reverted";
        }
        if (!to.empty()) {
          c.authority.change(watched_tick, to, reason);
          held.unlock();
          inbox->set_active(to);  // completes the tick here if its command is in
          held.lock();
          continue;
        }
        // Another controller kept in step (a standby) that has not answered: gone, or stuck
        // past the handover timeout while the active one answered, it is not waited for.
        for (const auto& late : inbox->lagging()) {
          const bool late_gone = !inbox->source_alive(late);
          if (!late_gone && !(inbox->arrived() && waited_s > c.handover_timeout_s)) continue;
          exec::log::warn("tick {}: {}{}: not waiting for it", watched_tick, late,
                          late_gone ? " is gone" : " has not answered within " + std::to_string(c.handover_timeout_s) + " s");
          held.unlock();
          inbox->drop(late);
          held.lock();
        }
        if ((gone || waited_s > 1.0) && !reported) {
          const std::string what = "waiting for the tecs/ActuatorCommand of tick " + std::to_string(watched_tick) + " (" + active + ")" +
                                   (gone ? ": its writer is gone (waiting for a replacement)" : "");
          exec::log::warn("{}", what);
          // Said with the lock released: the peer's answer may be waiting for it.
          held.unlock();
          c.status.write(watched_tick, dds::NodeState::waiting, what);
          held.lock();
          reported = true;
        }
        if (waited_s > c.peer_timeout_s) {
          result = "failed: lost peer " + active + ": no tecs/ActuatorCommand for tick " + std::to_string(watched_tick) +
                   fmt::format(" within {:g} s", c.peer_timeout_s);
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
  if (result.rfind("failed: ", 0) == 0) exec::log::error("{}", result.substr(8));
  return result;
}

std::string run_realtime(const DriverContext& c, exec::PeriodErrorHistogram& period_errors_ns) {
  exec::RateGroup rate_group(c.control_period_ns, c.start_ns);
  CommandInbox inbox(c.commands, c.segment_count, c.authority.active());
  core::ActuatorCommand command;
  command.reel_rate_m_per_s.assign(c.segment_count, 0.0);
  int missed = 0;  // consecutive ticks the active source has not answered in time
  std::string result = "completed";
  try {
    while (!c.cycle.done()) {
      const std::int64_t k = c.cycle.tick();
      if (!rate_group.wait_for_cycle(k, c.stop)) {
        result = "interrupted at tick " + std::to_string(k);
        break;
      }
      const std::int64_t deadline = rate_group.deadline_ns(k);
      const std::int64_t cycle_start = exec::monotonic_ns();
      c.cycle.set_period_error(rate_group.health().last_period_error_ns);
      if (auto to = c.authority.due_at(k)) {
        inbox.set_active(*to);
        missed = 0;
      }
      inbox.expect(k);
      c.cycle.publish();
      if (!c.want_commands) {
        c.cycle.advance(&command, cycle_start, deadline + c.control_period_ns);
        continue;
      }
      // The command answering this tick, until 90 % of the period has gone.
      const std::int64_t answer_by = deadline + c.control_period_ns - c.control_period_ns / 10;
      bool in = inbox.wait_until(answer_by, command);
      if (auto e = inbox.error()) throw std::runtime_error(*e);
      if (*c.stop) {
        result = "interrupted at tick " + std::to_string(k);
        break;
      }
      missed = in ? 0 : missed + 1;
      if (in) c.authority.answered();
      if (!in && missed >= c.failover_ticks) {
        // The active source has missed failover_ticks ticks in a row: a handover that did not
        // take goes back; else another source that answers takes over, from this tick.
        const std::vector<std::string> answered = inbox.answered();
        const bool revert =
            c.authority.awaiting_first_answer() && std::find(answered.begin(), answered.end(), c.authority.previous()) != answered.end();
        const std::string to = revert ? c.authority.previous() : c.authority.failover_candidate(answered);
        if (!to.empty() && inbox.command_of(to, command)) {
          c.authority.change(k, to, revert ? "reverted" : "failover");
          inbox.set_active(to);
          in = true;
          missed = 0;
        }
      }
      c.cycle.advance(in ? &command : nullptr, cycle_start, deadline + c.control_period_ns);
    }
  } catch (const std::exception& e) {
    exec::log::error("{}", e.what());
    result = std::string("failed: ") + e.what();
  }
  period_errors_ns = rate_group.period_errors();
  return result;
}

}  // namespace tecs::nodes
