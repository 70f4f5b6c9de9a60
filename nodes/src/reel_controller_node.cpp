#include "tecs/nodes/reel_controller_node.hpp"

#include <algorithm>

#include "tecs/controllers/control_error.hpp"
#include "tecs/core/timing.hpp"

namespace tecs::nodes {

ReelControllerLaw::ReelControllerLaw(const core::Scenario& scenario, const ReelControllerNodeOptions& opt, const dds::Domain& domain)
    : controller_(controllers::make_reel_controller(opt.controller.empty() ? scenario.control.reel_controller : opt.controller)),
      period_ns_(core::control_timing(scenario.simulation).control_period_ns),
      spec_{opt.source, scenario.crawler_index().has_value() && opt.read_guidance, opt.from_tick},
      commands_(domain, opt.source),
      output_(commands_) {
  controller_->configure(scenario);
  command_.reel_rate_m_per_s.assign(scenario.segments.size(), 0.0);  // all drives stopped until the first
  last_safe_ = command_;
}

void ReelControllerLaw::activate(const core::SensorFrame& frame) {
  if (!controller_->active()) controller_->activate(frame);
}

CycleResult ReelControllerLaw::cycle(const core::SensorFrame& f, const core::Guidance* g) {
  try {
    controller_->update(f.time_ns, period_ns_, f, g, command_);
  } catch (const controllers::ControlError& e) {
    return CycleResult::refusal(e.what());
  }
  commands_.write(command_, f.time_ns, dds::CommandOrigin::computed);
  last_safe_.tick = command_.tick;
  last_safe_.crawler_rate_m_per_s = command_.crawler_rate_m_per_s;
  std::copy(command_.reel_rate_m_per_s.begin(), command_.reel_rate_m_per_s.end(), last_safe_.reel_rate_m_per_s.begin());
  return CycleResult::computed();
}

void ReelControllerLaw::hold(std::int64_t tick, std::int64_t time_ns) {
  last_safe_.tick = tick;
  commands_.write(last_safe_, time_ns, dds::CommandOrigin::held);
}

void ReelControllerLaw::deactivate() {
  if (controller_->active()) controller_->deactivate();
}

}  // namespace tecs::nodes
