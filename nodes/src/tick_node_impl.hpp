#pragma once
// The node runtime's composition (tick_node.hpp): its DDS endpoints and listeners, the
// run-control handshake, and the two schedules: lockstep (tick_node.cpp, cycles on the receive
// thread) and real time (tick_node_realtime.cpp, cycles on the node's rate group).

#include <optional>

#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/nodes/tick_node.hpp"
#include "tick_node_parts.hpp"

namespace tecs::nodes::detail {

class TickNode {
 public:
  TickNode(TickLaw& law, const NodeOutput& output, const TickNodeSpec& spec, const NodeOptions& opt, const core::Scenario& sc,
           const dds::Domain& domain);
  core::ExitStatus run(const dds::Domain& domain);

 private:
  // Receive thread.
  void on_frames();
  void on_guidance();
  void on_run_control();
  // Lockstep: runs every tick whose inputs are in, from next_tick_ on. Takes the lock.
  void run_ready_ticks();
  std::int64_t next_ready_tick();
  void watch_guidance(std::unique_lock<std::mutex>& held);

  std::optional<core::ExitStatus> wait_for_run_control();
  std::optional<core::ExitStatus> wait_for_output_reader();
  core::ExitStatus lockstep();
  core::ExitStatus realtime();
  // Real time: the cycles of the rate group, anchored on the frames' arrivals.
  core::ExitStatus run_cycles(exec::RateGroup& rg, std::int64_t first_tick, std::int64_t phase_ns);

  TickLaw& law_;
  const NodeOutput& output_;
  const TickNodeSpec& spec_;
  const NodeOptions& opt_;
  const std::int64_t period_ns_;
  TickNodeState state_;
  TickInputs inputs_;
  TickCycle cycle_;
  std::optional<dds::SensorFrameReader> frames_;  // made once the output has a reader
  std::optional<dds::GuidanceReader> guidance_reader_;
  dds::RunControlReader run_control_;
  dds::StatusWriter status_;
  std::optional<dds::HealthWriter> health_writer_;
  Supervision supervision_;
  exec::RateGroupHealth lockstep_health_;
  // Lockstep's schedule.
  std::int64_t next_tick_ = -1;        // the tick to answer next (-1: the first frame's)
  bool guidance_lost_ = false;         // guidance gone for the peer timeout; ticks hold without waiting
  std::int64_t waiting_since_ns_ = 0;  // since when next_tick_'s frame waits for guidance
  Episode guidance_wait_;
};

}  // namespace tecs::nodes::detail
