#pragma once
// The executive of a node that answers the plant's ticks (the reel controller, the crawler
// planner), wired to DDS: its inputs, its cycles, its health, in the run's time mode (taken
// from tecs/RunControl, so a node on another host needs no flag for it).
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
// An input that is missing at the end of the window (or, in lockstep, for the peer timeout), stale (of
// another tick) or refused by the law (a ControlError: malformed or not finite) is never
// turned into an output: the node sends its last safe output again (hold), counts it in its
// rate group's health, and says which topic and tick, once per episode.
//
// Threads: the receive thread (listeners, lockstep cycles) and the calling thread (real-time
// cycles, supervision: heartbeats, health, a silent plant, signals, the end of the run); the
// law is called from one at a time, under one lock.

#include <cstdint>
#include <functional>
#include <string>

#include "node_options.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/domain.hpp"

namespace tecs::nodes {

struct TickNodeLaw {
  std::string node;             //!< its name on tecs/NodeStatus and tecs/RateGroupHealth
  bool reads_guidance = false;  //!< whether it reads tecs/Guidance at all
  //! Whether tick k's cycle needs the guidance of tick k (the reel controller: from tick 1 on,
  //! when a planner flies the run).
  std::function<bool(std::int64_t tick)> needs_guidance;
  //! Makes and writes tick frame.tick's output (guidance: null where not needed). Throws
  //! controllers::ControlError on input it must not use, before writing anything.
  std::function<void(const core::SensorFrame& frame, const core::Guidance* guidance)> compute;
  //! Writes the last safe output again, for tick `tick` (sim time time_ns).
  std::function<void(std::int64_t tick, std::int64_t time_ns)> hold;
  //! Called before each cycle and every 100 ms while waiting (maneuver requests), under the
  //! law's lock. May be empty.
  std::function<void()> idle;
  //! Readers its output writer has matched. The node reads no sensor frame before this is at
  //! least 1: the plant starts when its frame readers are there, and the first output must not
  //! be written before anyone can receive it (a volatile sample reaches only matched readers).
  std::function<std::uint32_t()> output_readers;
  //! Bytes its output's writer has sent again (lost datagrams), for its health report.
  std::function<std::uint64_t()> output_retransmitted_bytes;
  //! The first tick it answers: frames of earlier ticks are not used (a controller swapped in at
  //! a tick: it is activated on that tick's frame). 0: from its first frame on.
  std::int64_t from_tick = 0;
};

//! Runs the node until the plant's run is over (tecs/RunControl final_tick), the plant is lost,
//! or a signal. Returns the exit status: 0 the run finished; 1 the plant was lost or the node
//! failed; 2 stopped by a signal. Writes opt.health_report at the end.
int run_tick_node(const TickNodeLaw& law, const NodeOptions& options, const core::Scenario& scenario, const dds::Domain& domain);

}  // namespace tecs::nodes
