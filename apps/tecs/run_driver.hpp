#pragma once
// Drives a tick-stepped run to its end for a command: the output folder, a progress line on a
// terminal, Ctrl-C / SIGTERM stopping cleanly with everything written so far flushed, and the
// summary. Used by `tecs sim` (plant alone) and `tecs run` (closed loop in one process).

#include <functional>
#include <string>

#include "tecs/core/scenario.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::apps {

struct RunDriverOptions {
  std::string command;  //!< "sim", "run": for messages
  std::string out_dir;
  bool quiet = false;
};

//! Steps `step` until the plant has run the scenario's ticks, writing plant.measure() every
//! output interval. Returns the exit status: 0 completed, 1 failed or interrupted.
int drive_run(const RunDriverOptions& options, const core::Scenario& scenario, plant::Plant& plant, const std::function<void()>& step);

}  // namespace tecs::apps
