#pragma once
// Drives a tick-stepped run to its end for a command: a progress line on a terminal, Ctrl-C /
// SIGTERM stopping cleanly with everything written so far flushed, the summary, and the result
// line. Used by `tecs sim` (plant alone) and `tecs run` (closed loop in one process); the rules
// of each tick are the engine's (tecs/engine/tick_engine.hpp).

#include <functional>
#include <string>

#include "tecs/core/run_result.hpp"
#include "tecs/engine/run_sink.hpp"
#include "tecs/engine/tick_engine.hpp"

namespace tecs::apps {

struct RunDriverOptions {
  std::string command;  //!< "sim", "run": for messages
  bool quiet = false;
};

//! Writes the first row, then runs `tick` (one tick through `engine`) until the run's end or a
//! signal; the sink's summary follows. Returns the exit status: success, or failed (also when
//! interrupted).
core::ExitStatus drive_run(const RunDriverOptions& options, engine::TickEngine& engine, const engine::FolderSink& sink,
                           const std::function<void()>& tick);

}  // namespace tecs::apps
