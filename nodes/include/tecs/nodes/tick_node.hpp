#pragma once
// The node runtime of a node that answers the plant's ticks (the reel controller, the crawler
// planner), wired to DDS: its inputs, its cycles, its health, in the run's time mode (taken
// from tecs/RunControl, so a node on another host needs no flag for it). The law is the node's
// (tick_law.hpp); everything else is here.
//
//   lockstep:  tick k's cycle runs on DDS's receive thread as soon as its inputs are all in
//              (the sensor frame, and the guidance of tick k where the law needs it): no thread
//              hand-off, and a result that depends only on the inputs (docs/dds.md, speed).
//   real time: the node's own rate group on its own clock (exec/rate_group.hpp) runs a cycle
//              at each deadline with the inputs of the tick it runs, as a flight computer's
//              minor frame would, waiting for one not yet in until the end of its input window
//              (half a period after the deadline). Its schedule is anchored on the earliest
//              arrival of the sensor frames (arrival - tick * period, a minimum over the run, so
//              one late frame at the start cannot shift it) plus a quarter of the period.
//
// An input that is missing at the end of the window (or, in lockstep, for the peer timeout),
// stale (of another tick) or refused by the law (malformed or not finite) is never turned into
// an output: the node sends its last safe output again (hold), counts it in its rate group's
// health, and says which topic and tick, once per episode.
//
// Threads: the receive thread (listeners, lockstep cycles) and the calling thread (real-time
// cycles, supervision: heartbeats, health, a silent plant, signals, the end of the run); the
// law is called from one at a time, under one lock.

#include "tecs/core/run_result.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/dds/domain.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/tick_law.hpp"

namespace tecs::nodes {

//! Runs the node until the plant's run is over (tecs/RunControl final_tick), the plant is lost,
//! or a signal: success (the run finished), failed (the plant lost, the node failed), stopped
//! (a signal). Writes options.health_report at the end.
core::ExitStatus run_tick_node(TickLaw& law, const NodeOutput& output, const TickNodeSpec& spec, const NodeOptions& options,
                               const core::Scenario& scenario, const dds::Domain& domain);

}  // namespace tecs::nodes
