#include "tecs/controllers/reel_controller.hpp"

#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/core/constants.hpp"

namespace tecs::controllers {

void ReelController::configure(const core::Scenario& scenario) {
  if (state_ == State::active) throw ControlError(name() + ": configure while active; deactivate first");
  scenario_ = scenario;
  chain_ = chain_parameters(scenario_);
  on_configure(scenario_);
  state_ = State::configured;
}

void ReelController::activate(const core::SensorFrame& first) {
  if (state_ != State::configured) throw ControlError(name() + ": activate needs configure first");
  validate_sensors(first, chain_);
  on_activate(first);
  state_ = State::active;
}

core::ReelCommand ReelController::update(std::int64_t time_ns, std::int64_t period_ns, const core::SensorFrame& sensors) {
  if (state_ != State::active) {
    throw ControlError(name() + ": tick " + std::to_string(sensors.tick) + ": update before activate");
  }
  if (period_ns <= 0) throw ControlError(name() + ": tick " + std::to_string(sensors.tick) + ": period must be > 0 ns");
  if (sensors.time_ns != time_ns) {
    throw ControlError(name() + ": tick " + std::to_string(sensors.tick) + ": sensor time " +
                       std::to_string(sensors.time_ns) + " ns is not the update time " + std::to_string(time_ns) + " ns");
  }
  validate_sensors(sensors, chain_);
  core::ReelCommand cmd = on_update(static_cast<double>(period_ns) / static_cast<double>(core::kNanosecondsPerSecond), sensors);
  cmd.tick = sensors.tick;
  for (double r : cmd.reel_rate_m_per_s) require_finite(r, sensors.tick, [&] { return name() + " reel rate command"; });
  require_finite(cmd.crawler_rate_m_per_s, sensors.tick, [&] { return name() + " crawler rate command"; });
  return cmd;
}

void ReelController::deactivate() {
  if (state_ == State::active) state_ = State::configured;
}

}  // namespace tecs::controllers
