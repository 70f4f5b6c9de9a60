#pragma once
// `tecs launch`, the whole of it: the plan made and checked, the output folder cleared of a
// former run's files, the hosts and idle pollers when asked for, the supervised run, and its
// reports (every node's rate group gathered into rate_group.json, the handovers and hosts into
// launch.json, real time's health, the result line).

#include "tecs/launch/launch_options.hpp"

namespace tecs::launch {

//! The launcher's exit status: 0 the run completed (and its recording lost nothing); 1 it did
//! not (a node died, a bad option, samples lost); 128 + the signal that stopped it.
int run_launch(const LaunchOptions& options);

}  // namespace tecs::launch
