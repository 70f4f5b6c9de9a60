#pragma once
// One tick of the plant node, the same in both time modes: publish the telemetry of tick k,
// then advance with the commands that answered it (holding the last ones where a command is
// missing, as the rate group of a flight computer would).

#include <cstdint>
#include <optional>
#include <vector>

#include "command_inbox.hpp"
#include "progress.hpp"
#include "wall_second_ticks.hpp"

#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/plant/plant.hpp"
#include "tecs/plant/run_output.hpp"

namespace tecs::nodes {

class PlantCycle {
 public:
  //! want_crawler: whether crawler commands answer the ticks (else the feedforward stays 0).
  PlantCycle(const core::Scenario& scenario, plant::Plant& plant, plant::RunOutput& output,
             const dds::TelemetryWriters& telemetry, const dds::StatusWriter& status, bool want_reel,
             bool want_crawler, std::int64_t start_ns);

  //! Publishes the telemetry of the current tick (the last one with final_tick set).
  void publish(bool final_tick);
  //! Steps the plant over the current tick with `in` (a wanted command missing: counted late,
  //! the last one held). cycle_start_ns: when the tick's telemetry went out; overrun_after_ns:
  //! the end of the tick's period in real-time mode (0: no deadline) [CLOCK_MONOTONIC ns].
  void advance(const CommandInbox::Commands& in, std::int64_t cycle_start_ns, std::int64_t overrun_after_ns);
  //! The real-time rate group's wake-up error for the coming tick [ns].
  void set_period_error(std::int64_t error_ns) { health_.period_error_ns = error_ns; }
  void finish_progress() { progress_.finish(); }

  std::int64_t tick() const { return plant_.tick(); }
  bool done() const { return plant_.tick() >= plant_.timing().ticks; }
  const dds::TickHealth& health() const { return health_; }
  //! Ticks in each whole wall-clock second of the run so far.
  WallSecondTicks::Summary ticks_each_second() const { return wall_seconds_.summary(); }

 private:
  plant::Plant& plant_;
  plant::RunOutput& output_;
  const dds::TelemetryWriters& telemetry_;
  const dds::StatusWriter& status_;
  const bool want_reel_, want_crawler_;
  const std::size_t reference_body_;
  const std::optional<std::size_t> crawler_body_;
  const std::int64_t start_ns_;
  dds::TickHealth health_;
  core::ReelCommand last_reel_;
  core::CrawlerCommand last_crawler_;
  core::CrawlerCommand in_force_;  // the crawler command the plant runs with
  apps::Progress progress_;
  WallSecondTicks wall_seconds_;
  std::int64_t last_status_ns_ = 0;
};

}  // namespace tecs::nodes
