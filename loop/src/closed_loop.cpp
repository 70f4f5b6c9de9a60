#include "tecs/loop/closed_loop.hpp"

#include <stdexcept>

#include "tecs/core/node_names.hpp"

namespace tecs::loop {

ClosedLoop::ClosedLoop(const core::Scenario& scenario, const std::optional<std::string>& controller_name, engine::RunSink* sink)
    : plant_(scenario), sink_(sink), engine_(plant_, sink), authority_(std::string(core::names::kReelController), {}), scenario_(scenario) {
  engine_.sense();
  if (sink_) sink_->add_to_summary("handovers", engine::handovers_json(authority_.handovers()));
  add_controller(authority_.active(), controller_name.value_or(scenario.control.reel_controller), 0);
  if (scenario.crawler_index()) {
    planner_ = controllers::make_crawler_planner("mht");
    planner_->configure(scenario);
    planner_->activate(engine_.frame());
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

const core::ActuatorCommand& ClosedLoop::last_command() const {
  for (const auto& c : controllers_) {
    if (c.source == authority_.active()) return c.command;
  }
  return controllers_.front().command;
}

void ClosedLoop::update_controllers(std::int64_t k, std::int64_t period_ns) {
  const core::SensorFrame& sensors = engine_.frame();
  applied_guidance_ = have_guidance_;
  const core::Guidance* g = applied_guidance_ ? &guidance_[current_] : nullptr;
  for (auto& c : controllers_) {
    if (k < c.from_tick) continue;
    if (!c.law->active()) c.law->activate(sensors);
    c.law->update(sensors.time_ns, period_ns, sensors, g, c.command);
  }
  if (planner_) {
    planner_->update(sensors.time_ns, period_ns, sensors, guidance_[1 - current_]);
    current_ = 1 - current_;
    have_guidance_ = true;
  }
}

const ClosedLoop::Controller& ClosedLoop::applied_controller(std::int64_t k) {
  const Controller* active = find(authority_.active());
  if (!active) throw std::invalid_argument("hand over to " + authority_.active() + ": no such controller");
  if (k < active->from_tick) {
    throw std::invalid_argument(authority_.active() + " is applied at tick " + std::to_string(k) + " before it starts");
  }
  return *active;
}

void ClosedLoop::apply_due_handover(std::int64_t k) {
  if (authority_.due_at(k) && sink_) sink_->add_to_summary("handovers", engine::handovers_json(authority_.handovers()));
}

void ClosedLoop::step() {
  const std::int64_t k = plant_.tick();
  engine_.sense();
  apply_due_handover(k);
  update_controllers(k, plant_.timing().control_period_ns);
  const Controller& active = applied_controller(k);
  authority_.answered();
  engine_.advance(&active.command);
}

}  // namespace tecs::loop
