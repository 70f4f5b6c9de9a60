#pragma once
// What `tecs launch` is asked for, as its command line gives it (apps/tecs/launch_command.cpp
// parses into this; launch_plan.hpp turns it into a plan before anything starts).

#include <cstdint>
#include <string>
#include <vector>

#include "tecs/dds/codec.hpp"

namespace tecs::launch {

//! Who records the run: the plant in its own process, or a tecs-recorder node.
enum class RecorderKind { plant, process };

struct LaunchOptions {
  std::string scenario;
  std::string out;                   //!< empty: out/<scenario name>
  std::vector<std::string> without;  //!< nodes left out for the user's own
  dds::TimeMode mode = dds::TimeMode::lockstep;
  std::string dds_config;
  std::string keystore;                        //!< --secure DIR: every node runs with its identity in this keystore
  std::string hosts;                           //!< --hosts FILE: each node on a host of its own (network namespaces made for the run)
  std::uint32_t domain = 0;                    //!< 0: one of the run's own (from the launcher's pid and time)
  std::string partition;                       //!< empty: one of the run's own
  std::string controller;                      //!< the reel-controller node's implementation (empty: the scenario's)
  std::vector<std::string> known_controllers;  //!< the reel controllers the nodes have: --controller and --swap are checked
                                               //!< against them before anything starts (empty: not checked)
  double peer_timeout_s = 10.0;                //!< a peer silent this long during the run is lost [s]
  double match_timeout_s = 30.0;               //!< the nodes wait this long for their peers at start-up [s]
  bool no_record = false;
  bool pin = false;
  std::vector<std::string> cpu;            //!< NODE=CPUS
  bool record_instances = false;           //!< the per-instance telemetry topics too
  std::vector<std::string> record_topics;  //!< empty: every topic but the per-instance ones
  std::int64_t record_every = 1;           //!< per-tick topics: every Nth tick
  RecorderKind recorder = RecorderKind::plant;
  int live_port = 0;                 //!< > 0: a tecs bridge on this port (Foxglove Studio, live)
  int rt_priority = 0;               //!< SCHED_FIFO priority of the nodes (0: the default policy)
  bool idle_poll = false;            //!< keep every CPU busy at idle priority while the run lasts
  std::vector<std::string> standby;  //!< nodes to back with a hot standby (reel-controller)
  std::vector<std::string> respawn;  //!< NODE or NODE=N: restart it when it dies, at most N times (3)
  std::vector<std::string> swaps;    //!< TICK:CONTROLLER, as tecs run --swap
  bool detach = false;               //!< the nodes run on if the launcher dies (default: they stop with it)
  double handover_timeout_s = 5.0;
  int failover_ticks = 2;
};

}  // namespace tecs::launch
