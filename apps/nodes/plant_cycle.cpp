#include "plant_cycle.hpp"

#include <algorithm>

#include <unistd.h>

#include "node_options.hpp"
#include "tecs/loop/signal_mapping.hpp"

namespace tecs::nodes {

PlantCycle::PlantCycle(const core::Scenario& scenario, plant::Plant& plant, plant::RunOutput& output,
                       const dds::TelemetryWriters& telemetry, const dds::StatusWriter& status,
                       bool want_reel, bool want_crawler, std::int64_t start_ns)
    : plant_(plant),
      output_(output),
      telemetry_(telemetry),
      status_(status),
      want_reel_(want_reel),
      want_crawler_(want_crawler),
      reference_body_(core::reference_body_index(scenario)),
      crawler_body_(scenario.crawler_index()),
      start_ns_(start_ns),
      // On a terminal (the launcher's children share it): sim time, speed, time left.
      progress_(isatty(STDERR_FILENO) != 0, static_cast<double>(plant.timing().duration_ns) * 1e-9),
      wall_seconds_(start_ns) {
  last_reel_.reel_rate_m_per_s.assign(scenario.segments.size(), 0.0);
  in_force_.reel_feedforward_m_per_s.assign(scenario.segments.size(), 0.0);
  last_crawler_ = in_force_;
}

void PlantCycle::publish(bool final_tick) {
  const plant::Measurements m = plant_.measure();
  const core::SensorFrame frame = loop::sense(m, reference_body_, in_force_, crawler_body_);
  std::vector<Eigen::Vector3d> sf(m.bodies.size());
  for (std::size_t i = 0; i < m.bodies.size(); ++i) sf[i] = m.bodies[i].specific_force_sbrf_m_per_s2;
  dds::publish_telemetry(telemetry_, frame, sf, health_, final_tick);
}

void PlantCycle::advance(const CommandInbox::Commands& in, std::int64_t cycle_start_ns, std::int64_t overrun_after_ns) {
  const std::int64_t k = plant_.tick();
  if (!CommandInbox::complete(in, want_reel_, want_crawler_)) ++health_.late_commands;
  if (in.reel) last_reel_ = *in.reel;
  if (in.crawler) last_crawler_ = *in.crawler;
  in_force_ = last_crawler_;
  plant_.apply(loop::combine(last_reel_, want_crawler_ ? last_crawler_ : in_force_));
  plant_.step();
  const std::int64_t end = monotonic_ns();
  health_.max_cycle_ns = std::max(health_.max_cycle_ns, end - cycle_start_ns);
  if (overrun_after_ns > 0 && end > overrun_after_ns) ++health_.overruns;
  wall_seconds_.tick_ended(end);
  if (plant_.tick() % plant_.timing().ticks_per_output == 0) {
    output_.write(plant_.measure());
    progress_.update(plant_.time_s(), static_cast<double>(end - start_ns_) * 1e-9);
  }
  if (end - last_status_ns_ > 1'000'000'000LL) {
    status_.write(k, dds::NodeState::running, "");
    last_status_ns_ = end;
  }
}

}  // namespace tecs::nodes
