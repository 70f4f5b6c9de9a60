#pragma once
// The plant node's loop (tecs-plant), apart from its command line.

#include <string>
#include <vector>

#include "node_options.hpp"
#include "plant_recording.hpp"

namespace tecs::nodes {

struct PlantNodeOptions {
  NodeOptions node;
  std::string out_dir;
  std::string mode = "lockstep";
  bool without_reel_controller = false;      //!< open loop: no tecs/ActuatorCommand is waited for
  std::string source = "reel-controller";    //!< the controller applied from tick 0
  std::vector<std::string> standby_sources;  //!< failover candidates, in order (empty: any other that answers)
  std::vector<std::string> handovers;        //!< TICK:SOURCE, applied as handover requests
  double handover_timeout_s = 5.0;           //!< lockstep: a source handed over to must answer within this [s]
  int failover_ticks = 2;                    //!< real time: ticks the active source may miss before another takes over
  int expected_frame_readers = -1;           //!< tecs/SensorFrame readers before tick 0; -1: the scenario's nodes
  int expected_instance_readers = 0;         //!< readers of the per-instance telemetry topics before tick 0
  PlantRecordingOptions recording;           //!< the plant's own recording (file empty: none)
  double record_linger_s = 3.0;  //!< after the final tick, record until the other nodes' writers are gone, at most this long [s]
};

//! Returns the exit status: 0 completed, 1 failed (a peer lost, bad input), 2 stopped by a
//! signal, 3 completed but its recording lost samples (recording.json says which).
int run_plant_node(const PlantNodeOptions& options);

}  // namespace tecs::nodes
