#include "tecs/loop/closed_loop.hpp"

#include <algorithm>
#include <stdexcept>

#include "tecs/plant/sensor_actuator_mapping.hpp"

namespace tecs::loop {

ClosedLoop::ClosedLoop(const core::Scenario& scenario, const std::optional<std::string>& controller_name)
    : plant_(scenario), reference_body_(core::reference_body_index(scenario)), scenario_(scenario) {
  plant::sense(plant_.measure(), reference_body_, sensors_);
  add_controller(active_, controller_name.value_or(scenario.control.reel_controller), 0);
  if (scenario.crawler_index()) {
    planner_ = controllers::make_crawler_planner("mht");
    planner_->configure(scenario);
    planner_->activate(sensors_);
  }
}

ClosedLoop::Controller* ClosedLoop::find(const std::string& source) {
  for (auto& c : controllers_) {
    if (c.source == source) return &c;
  }
  return nullptr;
}

void ClosedLoop::add_controller(const std::string& source, const std::string& name, std::int64_t from_tick) {
  if (find(source)) throw std::invalid_argument("a reel controller " + source + " is already in the loop");
  if (from_tick < plant_.tick()) {
    throw std::invalid_argument(source + ": tick " + std::to_string(from_tick) + " has passed (the loop is at tick " +
                                std::to_string(plant_.tick()) + ")");
  }
  Controller c;
  c.source = source;
  c.law = controllers::make_reel_controller(name);
  c.law->configure(scenario_);
  c.from_tick = from_tick;
  controllers_.push_back(std::move(c));
}

void ClosedLoop::hand_over(std::int64_t tick, const std::string& source) {
  handovers_.emplace_back(tick, source);
  std::stable_sort(handovers_.begin(), handovers_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

const core::ActuatorCommand& ClosedLoop::last_command() const {
  for (const auto& c : controllers_) {
    if (c.source == active_) return c.command;
  }
  return controllers_.front().command;
}

void ClosedLoop::step() {
  const std::int64_t k = plant_.tick();
  const std::int64_t period_ns = plant_.timing().control_period_ns;
  plant::sense(plant_.measure(), reference_body_, sensors_);
  while (!handovers_.empty() && handovers_.front().first <= k) {
    if (!find(handovers_.front().second)) throw std::invalid_argument("hand over to " + handovers_.front().second + ": no such controller");
    active_ = handovers_.front().second;
    handovers_.erase(handovers_.begin());
  }
  applied_guidance_ = have_guidance_;
  const core::Guidance* g = applied_guidance_ ? &guidance_[current_] : nullptr;
  for (auto& c : controllers_) {
    if (k < c.from_tick) continue;
    if (!c.law->active()) c.law->activate(sensors_);
    c.law->update(sensors_.time_ns, period_ns, sensors_, g, c.command);
  }
  if (planner_) {
    planner_->update(sensors_.time_ns, period_ns, sensors_, guidance_[1 - current_]);
    current_ = 1 - current_;
    have_guidance_ = true;
  }
  const Controller* active = find(active_);
  if (k < active->from_tick) throw std::invalid_argument(active_ + " is applied at tick " + std::to_string(k) + " before it starts");
  plant_.apply(plant::actuator_commands(active->command));
  plant_.step();
}

}  // namespace tecs::loop
