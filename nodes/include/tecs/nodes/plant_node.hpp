#pragma once
// The plant node's loop (tecs-plant), apart from its command line.

#include <string>
#include <vector>

#include "tecs/core/node_names.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/plant_recording.hpp"

namespace tecs::nodes {

struct PlantNodeOptions {
  NodeOptions node;
  std::string out_dir;
  dds::TimeMode mode = dds::TimeMode::lockstep;
  bool without_reel_controller = false;              //!< open loop: no tecs/ActuatorCommand is waited for
  std::string source{core::names::kReelController};  //!< the controller applied from tick 0
  std::vector<std::string> standby_sources;          //!< failover candidates, in order (empty: no failover)
  std::vector<std::string> handovers;                //!< TICK:SOURCE, applied as handover requests
  double handover_timeout_s = 5.0;                   //!< lockstep: a source handed over to must answer within this [s]
  int failover_ticks = 2;                            //!< real time: ticks the active source may miss before a standby takes over
  int expected_frame_readers = -1;                   //!< tecs/SensorFrame readers before tick 0; -1: the scenario's nodes
  int expected_instance_readers = 0;                 //!< readers of the per-instance telemetry topics before tick 0
  PlantRecordingOptions recording;                   //!< the plant's own recording (file empty: none)
  double record_linger_s = 3.0;  //!< after the final tick, record until the other nodes' writers are gone, at most this long [s]
};

//! Returns the exit status: success (completed), failed (a peer lost, bad input), stopped (by
//! a signal), lost_data (completed, but its recording lost samples: recording.json says which).
core::ExitStatus run_plant_node(const PlantNodeOptions& options);

}  // namespace tecs::nodes
