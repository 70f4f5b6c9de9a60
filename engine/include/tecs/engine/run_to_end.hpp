#pragma once
// A run's ticks from the current one to the end, for whoever runs the plant in process (tecs
// sim and run, a sweep's case, studies): one tick at a time through `tick` (which advances the
// engine), a stop asked for between ticks, the progress line on every row. What a tick throws
// ends the run as failed, naming it.

#include <functional>

#include "tecs/core/run_result.hpp"
#include "tecs/engine/progress.hpp"
#include "tecs/engine/tick_engine.hpp"

namespace tecs::engine {

struct RunEnd {
  core::RunResult result;
  double wall_s = 0.0;  //!< wall time of the ticks [s]
};

//! Runs the ticks until the engine is done, stop() is true (interrupted) or a tick throws
//! (failed); then the sink's summary (TickEngine::finish). stop and progress may be empty/null.
RunEnd run_to_end(TickEngine& engine, const std::function<void()>& tick, const std::function<bool()>& stop = {},
                  Progress* progress = nullptr);

}  // namespace tecs::engine
