#pragma once
// One tick of the plant node, the same in both time modes: publish the sensors of tick k, then
// advance with the actuator command that answered it: the reel controller's, applied as it is,
// or, where it is missing (late) or refused (it does not fit the chain), the last one held, as
// a drive's electronics would hold their last set point. Counted in the plant's rate-group
// health, which goes out on tecs/RateGroupHealth about once a second.

#include <cstdint>
#include <string>
#include <vector>

#include "progress.hpp"

#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/exec/rate_group.hpp"
#include "tecs/exec/wall_second_ticks.hpp"
#include "tecs/plant/plant.hpp"
#include "tecs/plant/run_output.hpp"

namespace tecs::nodes {

//! The DDS side of the plant node: its writers.
struct PlantWriters {
  const dds::TelemetryWriters& telemetry;
  const dds::StatusWriter& status;
  const dds::HealthWriter& health;
  const dds::RunControlWriter& run_control;
};

class PlantCycle {
 public:
  PlantCycle(const core::Scenario& scenario, plant::Plant& plant, plant::RunOutput& output, const PlantWriters& writers,
             std::int64_t start_ns);

  //! Publishes the sensors of the current tick.
  void publish();
  //! Steps the plant over the current tick with `command` (null: it is late; the last one is
  //! held). cycle_start_ns: when the tick's sensors went out; overrun_after_ns: the end of the
  //! tick's period in real time (0: no deadline) [CLOCK_MONOTONIC ns].
  void advance(const core::ActuatorCommand* command, std::int64_t cycle_start_ns, std::int64_t overrun_after_ns);
  //! The real-time rate group's wake-up error for the coming tick [ns].
  void set_period_error(std::int64_t error_ns) { health_.last_period_error_ns = error_ns; }
  void finish_progress() { progress_.finish(); }
  //! Publishes the health now (also done about once a second by advance).
  void publish_health() const;

  std::int64_t tick() const { return plant_.tick(); }
  bool done() const { return plant_.tick() >= plant_.timing().ticks; }
  const exec::RateGroupHealth& health() const { return health_; }
  //! Ticks in each whole wall-clock second of the run so far.
  exec::WallSecondTicks::Summary ticks_each_second() const { return wall_seconds_.summary(); }

 private:
  const core::Scenario& scenario_;
  plant::Plant& plant_;
  plant::RunOutput& output_;
  PlantWriters writers_;
  const std::size_t reference_body_;
  const std::int64_t start_ns_;
  exec::RateGroupHealth health_;
  core::ActuatorCommand applied_;  // the command in force (held when one is late or refused)
  core::SensorFrame frame_;        // kept from tick to tick
  std::vector<Eigen::Vector3d> specific_force_;
  bool refusing_ = false;  // a refusal has been said and not yet cleared
  apps::Progress progress_;
  exec::WallSecondTicks wall_seconds_;
  std::int64_t last_status_ns_ = 0;
};

}  // namespace tecs::nodes
