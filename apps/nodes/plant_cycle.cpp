#include "plant_cycle.hpp"

#include <algorithm>

#include <unistd.h>

#include "tecs/exec/clock.hpp"
#include "tecs/plant/sensor_actuator_mapping.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::nodes {

PlantCycle::PlantCycle(const core::Scenario& scenario, plant::Plant& plant, plant::RunOutput& output, const PlantWriters& writers,
                       std::int64_t start_ns)
    : scenario_(scenario),
      plant_(plant),
      output_(output),
      writers_(writers),
      reference_body_(core::reference_body_index(scenario)),
      start_ns_(start_ns),
      specific_force_(scenario.bodies.size(), Eigen::Vector3d::Zero()),
      // On a terminal (the launcher's children share it): sim time, speed, time left.
      progress_(isatty(STDERR_FILENO) != 0, static_cast<double>(plant.timing().duration_ns) * 1e-9),
      wall_seconds_(start_ns) {
  applied_.reel_rate_m_per_s.assign(scenario.segments.size(), 0.0);  // every drive stopped until the first command
}

void PlantCycle::publish() {
  exec::log::set_sim_time(plant_.tick(), plant_.time_ns());
  const plant::Measurements m = plant_.measure();
  plant::sense(m, reference_body_, frame_);
  for (std::size_t i = 0; i < m.bodies.size(); ++i) specific_force_[i] = m.bodies[i].specific_force_sbrf_m_per_s2;
  dds::publish_telemetry(writers_.telemetry, frame_, specific_force_);
}

void PlantCycle::publish_health() const { writers_.health.write(plant_.tick(), plant_.time_ns(), health_); }

void PlantCycle::advance(const core::ActuatorCommand* command, std::int64_t cycle_start_ns, std::int64_t overrun_after_ns) {
  const std::int64_t k = plant_.tick();
  std::string why;
  if (!command) {
    ++health_.late_inputs;
    ++health_.held_commands;
  } else if (!plant::command_fits(*command, scenario_, &why)) {
    ++health_.refused_inputs;
    ++health_.held_commands;
    if (!refusing_) exec::log::error("{}: refused, holding the last command", why);
    refusing_ = true;
  } else {
    applied_.tick = command->tick;
    applied_.crawler_rate_m_per_s = command->crawler_rate_m_per_s;
    std::copy(command->reel_rate_m_per_s.begin(), command->reel_rate_m_per_s.end(), applied_.reel_rate_m_per_s.begin());
    if (refusing_) exec::log::warn("tick {}: tecs/ActuatorCommand fits again", k);
    refusing_ = false;
  }
  plant_.apply(plant::actuator_commands(applied_));
  plant_.step();
  const std::int64_t end = exec::monotonic_ns();
  exec::count_cycle(health_, cycle_start_ns, end);
  if (overrun_after_ns > 0 && end > overrun_after_ns) ++health_.slips;
  wall_seconds_.tick_ended(end);
  if (plant_.tick() % plant_.timing().ticks_per_output == 0) {
    output_.write(plant_.measure());
    progress_.update(plant_.time_s(), static_cast<double>(end - start_ns_) * 1e-9);
  }
  if (end - last_status_ns_ > 1'000'000'000LL) {
    writers_.status.write(k, dds::NodeState::running, "");
    publish_health();
    last_status_ns_ = end;
  }
}

}  // namespace tecs::nodes
