#include "responder.hpp"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "tecs/dds/data_listener.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::nodes {

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

// What the DDS listener and the supervising thread share, under `lock`.
struct Progress {
  std::mutex lock;
  std::condition_variable changed;  // the run ended (final tick or an error)
  std::int64_t last_tick = -1;
  std::int64_t last_heard_ns = 0;
  bool finished = false;
  std::optional<std::string> error;
};

}  // namespace

int respond_to_ticks(const std::string& node, const NodeOptions& opt, const core::Scenario& scenario,
                     const dds::Domain& domain, const std::function<void(const core::SensorFrame&)>& answer,
                     const std::function<void()>& idle) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // The tick's frame comes whole in its PlantTick (one sample, one packet, per tick).
  dds::Reader<tecs_msg_PlantTick> ticks(domain);
  dds::StatusWriter status(domain, node);
  Progress progress;
  progress.last_heard_ns = monotonic_ns();

  // On DDS's receive thread, as each PlantTick is delivered.
  auto on_tick = [&] {
    std::lock_guard<std::mutex> hold(progress.lock);
    if (progress.finished || progress.error) return;
    ticks.take([&](const tecs_msg_PlantTick& t) {
      if (progress.finished || progress.error || t.stamp.tick <= progress.last_tick) return;
      progress.last_heard_ns = monotonic_ns();
      progress.last_tick = t.stamp.tick;
      if (t.final_tick) {
        progress.finished = true;
        progress.changed.notify_one();
        return;
      }
      try {
        if (t.segments._length != scenario.segments.size() || t.bodies._length != scenario.bodies.size()) {
          throw std::runtime_error("tecs/PlantTick tick " + std::to_string(t.stamp.tick) + " has " +
                                   std::to_string(t.segments._length) + " segments and " + std::to_string(t.bodies._length) +
                                   " bodies; the scenario " + std::to_string(scenario.segments.size()) + " and " +
                                   std::to_string(scenario.bodies.size()));
        }
        if (idle) idle();
        answer(dds::frame_from_msg(t));
      } catch (const std::exception& e) {
        progress.error = e.what();
        progress.changed.notify_one();
      }
    });
  };

  status.write(-1, dds::NodeState::ready, "waiting for the plant");
  std::int64_t last_status_ns = 0;
  bool reported_silence = false;
  std::int64_t reported_tick = -1;
  int exit_status = 2;
  {
    // A failure to take (a DDS error) ends the run like a bad tick does.
    auto on_error = [&](const std::string& what) {
      std::lock_guard<std::mutex> hold(progress.lock);
      if (!progress.error) progress.error = "taking tecs/PlantTick: " + what;
      progress.changed.notify_one();
    };
    dds::DataListener listener(ticks.handle(), on_tick, on_error);
    on_tick();  // what arrived before the listener was attached
    std::unique_lock<std::mutex> held(progress.lock);
    while (!g_stop) {
      progress.changed.wait_for(held, std::chrono::milliseconds(100));
      if (progress.finished) {
        status.write(progress.last_tick, dds::NodeState::finished,
                     "the plant finished at tick " + std::to_string(progress.last_tick));
        exit_status = 0;
        break;
      }
      if (progress.error) {
        std::cerr << node << ": error: " << *progress.error << "\n";
        status.write(progress.last_tick, dds::NodeState::failed, *progress.error);
        exit_status = 1;
        break;
      }
      if (idle) idle();
      const std::int64_t now = monotonic_ns();
      const std::int64_t last_tick = progress.last_tick;
      if (reported_silence && last_tick != reported_tick) {
        std::cerr << node << ": the plant is back at tick " << last_tick << "\n";
        reported_silence = false;
      }
      const double silent_s = static_cast<double>(now - progress.last_heard_ns) * 1e-9;
      const double limit_s = last_tick < 0 ? opt.match_timeout_s : opt.peer_timeout_s;
      if (silent_s > 1.0 && !reported_silence) {
        const std::string what = last_tick < 0 ? "no telemetry from the plant yet"
                                               : "the plant has been silent since tick " + std::to_string(last_tick);
        std::cerr << node << ": " << what << "\n";
        status.write(last_tick, dds::NodeState::waiting, what);
        reported_silence = true;
        reported_tick = last_tick;
      }
      if (silent_s > limit_s) {
        const std::string what = last_tick < 0 ? "no telemetry from the plant within " + std::to_string(limit_s) + " s"
                                               : "lost the plant: silent since tick " + std::to_string(last_tick) +
                                                     " for " + std::to_string(silent_s) + " s";
        std::cerr << node << ": error: " << what << "\n";
        status.write(last_tick, dds::NodeState::failed, what);
        exit_status = 1;
        break;
      }
      // Running: said as soon as the first tick is answered, then every second.
      if (last_tick >= 0 && (last_status_ns == 0 || now - last_status_ns > 1'000'000'000LL)) {
        status.write(last_tick, dds::NodeState::running, "");
        last_status_ns = now;
      }
    }
    if (exit_status == 2) {
      status.write(progress.last_tick, dds::NodeState::finished, "stopped by a signal");
    }
    progress.finished = true;  // a callback still running returns at once
  }  // the listeners detach here, after any call in progress has returned
  return exit_status;
}

}  // namespace tecs::nodes
