#pragma once
// Between TECS signals (core/signals.hpp) and the DDS samples of tecs.idl. Doubles pass
// through unchanged, so a frame sent and received is bit-identical to the one in process.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::dds {

//! The health a plant's rate group reports with every tick.
struct TickHealth {
  std::int64_t late_commands = 0;
  std::int64_t overruns = 0;
  std::int64_t max_cycle_ns = 0;
  std::int64_t period_error_ns = 0;
};

struct TelemetryWriters {
  //! Registers the scenario's instances up front: segments 0..segment_count-1, bodies 0..body_count-1.
  TelemetryWriters(const Domain& d, std::size_t segment_count, std::size_t body_count);
  Writer<tecs_msg_SegmentTelemetry> segments;
  Writer<tecs_msg_AccelSample> accel;
  Writer<tecs_msg_NavSample> nav;
  Writer<tecs_msg_PlantTick> tick;  //!< written last: the tick is complete
  // The PlantTick's sequences, kept from tick to tick (no allocation per tick).
  mutable std::vector<tecs_msg_SegmentState> segment_states;
  mutable std::vector<tecs_msg_BodyState> body_states;
};

//! Writes one tick: every segment, accelerometer and navigation sample, then the PlantTick,
//! which carries the whole frame as well.
void publish_telemetry(const TelemetryWriters& w, const core::SensorFrame& frame,
                       const std::vector<Eigen::Vector3d>& specific_force_sbrf_m_per_s2, const TickHealth& health,
                       bool final_tick);

//! The sensor frame a PlantTick carries (what the controllers take); its final_tick aside.
core::SensorFrame frame_from_msg(const tecs_msg_PlantTick& t);

void write_reel_command(const Writer<tecs_msg_ReelCommand>& w, const core::ReelCommand& cmd, std::int64_t time_ns);
core::ReelCommand from_msg(const tecs_msg_ReelCommand& m);

void write_crawler_command(const Writer<tecs_msg_CrawlerCommand>& w, const core::CrawlerCommand& cmd, std::int64_t time_ns);
core::CrawlerCommand from_msg(const tecs_msg_CrawlerCommand& m);

tecs_msg_ManeuverRequest to_msg(const core::Maneuver& m, std::int64_t request_id);
core::Maneuver from_msg(const tecs_msg_ManeuverRequest& m);

//! Node state in NodeStatus.
enum class NodeState : std::int32_t { starting = 0, ready = 1, running = 2, waiting = 3, finished = 4, failed = 5 };
//! One node's heartbeat on tecs/NodeStatus. The node's instance is registered once, for the
//! writer's life (Writer::register_instance): a heartbeat that nobody reads does not make and
//! free an instance every second.
class StatusWriter {
 public:
  StatusWriter(const Domain& domain, std::string node);
  //! Writes and sends at once: the node's state at `tick` (-1 before the first) and why.
  void write(std::int64_t tick, NodeState state, const std::string& message) const;
  const std::string& node() const { return node_; }
  //! Whether the node's instance is held (it is, from construction on).
  bool holds_instance() const;

 private:
  Writer<tecs_msg_NodeStatus> writer_;
  std::string node_;
};

}  // namespace tecs::dds
