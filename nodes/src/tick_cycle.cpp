#include <algorithm>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/log.hpp"
#include "tick_node_parts.hpp"

namespace tecs::nodes::detail {

namespace {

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

}  // namespace

void HoldReport::held(std::int64_t tick, const std::string& why) {
  ++count_;
  if (episode_.begin()) exec::log::warn("tick {}: {}: holding the last command", tick, why);
}

void HoldReport::ok(std::int64_t tick) {
  if (episode_.end()) exec::log::warn("tick {}: inputs good again after {} held ticks", tick, count_);
  count_ = 0;
}

TickInputs::TickInputs(const core::Scenario& sc, const TickNodeSpec& s, const TickLaw& l)
    : spec(s),
      law(l),
      frames(frame_prototype(sc)),
      guidance(guidance_prototype(sc)),
      frame(frame_prototype(sc)),
      guidance_copy(guidance_prototype(sc)) {}

void TickCycle::hold(std::int64_t k, std::int64_t time_ns, exec::RateGroupHealth& h, const std::string& why, bool late) {
  ++(late ? h.late_inputs : h.refused_inputs);
  ++h.held_commands;
  report_.held(k, why);
  law_.hold(k, time_ns);
}

void TickCycle::run(std::int64_t k, bool realtime, exec::RateGroupHealth& h) {
  if (k >= run_ticks_) return;  // the final state's frame: no command, no guidance follows it
  const std::int64_t start = exec::monotonic_ns();
  law_.idle();
  const std::int64_t time_ns = k * period_ns_;
  exec::log::set_sim_time(k, time_ns);
  const bool need_guidance = inputs_.guidance_needed(k);
  if (!inputs_.frames.copy(k, inputs_.frame)) {
    // Real time only: lockstep runs a tick when its frame is in.
    hold(k, time_ns, h,
         "no tecs/SensorFrame of tick " + std::to_string(k) + " at the cycle (newest: tick " +
             std::to_string(inputs_.frames.newest_tick()) + ")",
         true);
  } else if (need_guidance && !inputs_.guidance.copy(k, inputs_.guidance_copy)) {
    hold(k, time_ns, h,
         "no tecs/Guidance of tick " + std::to_string(k) + (realtime ? " at the cycle" : " (the planner is lost)") + " (newest: tick " +
             std::to_string(inputs_.guidance.newest_tick()) + ")",
         true);
  } else {
    if (!activated_) law_.activate(inputs_.frame);
    activated_ = true;
    const CycleResult r = law_.cycle(inputs_.frame, need_guidance ? &inputs_.guidance_copy : nullptr);
    if (r.refused) {
      hold(k, time_ns, h, "input refused: " + r.why, false);
    } else {
      report_.ok(k);
    }
  }
  if (!realtime) exec::count_cycle(h, start, exec::monotonic_ns());
}

}  // namespace tecs::nodes::detail
