#pragma once
// `tecs conform --node reel-controller`: a reel controller someone brings (hardware, or software
// on any DDS) held to the contract before it joins a run. This process stands in for the rest
// of the stack: the plant (the scenario's, in process, stepped by the node's own commands), the
// crawler planner (its guidance), the run control; it feeds the node a run of `ticks` ticks with
// one fault of each kind (fault_plan.hpp) and checks every answer (conform_report.hpp).

#include <cstdint>
#include <string>

#include "tecs/conform/conform_report.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/domain.hpp"

namespace tecs::conform {

struct ConformOptions {
  std::string source = "reel-controller";  //!< the source the node answers as
  dds::TimeMode mode = dds::TimeMode::lockstep;
  std::int64_t ticks = 1000;
  double match_timeout_s = 30.0;      //!< for the node's endpoints
  double node_peer_timeout_s = 10.0;  //!< the node's own: how long it waits for a missing input before it holds (lockstep)
  double stop_timeout_s = 10.0;       //!< for the node to leave after final_tick
};

//! Runs the checks against the node on `domain` (its partition). The scenario is the run's: the
//! node gets it on tecs/Scenario too (its YAML text is `yaml`).
ConformReport conform_reel_controller(const dds::Domain& domain, const core::Scenario& scenario, const std::string& yaml,
                                      const ConformOptions& opt);

}  // namespace tecs::conform
