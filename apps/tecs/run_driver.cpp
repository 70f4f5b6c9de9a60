#include "run_driver.hpp"

#include <unistd.h>

#include "tecs/engine/progress.hpp"
#include "tecs/engine/run_to_end.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/exec/stop_signal.hpp"

namespace tecs::apps {

core::ExitStatus drive_run(const RunDriverOptions& opt, engine::TickEngine& engine, const engine::FolderSink& sink,
                           const std::function<void()>& tick) {
  const exec::StopOnSignal stop_on_signal;
  const plant::Plant& plant = engine.plant();
  engine::Progress progress(!opt.quiet && isatty(STDERR_FILENO), static_cast<double>(plant.timing().duration_ns) * 1e-9);
  engine.start();
  const engine::RunEnd end = engine::run_to_end(
      engine, tick, [] { return exec::stop_requested(); }, &progress);
  const std::string what =
      fmt::format("tecs {}: {}: {}, {} s simulated in {:.3f} s wall; wrote {} (timeseries.csv, summary.json)", opt.command,
                  plant.scenario().name, end.result.text(), plant.time_s(), end.wall_s, sink.dir().string());
  exec::say(what);
  if (!end.result.ok()) exec::log::error("{}", what);
  return core::exit_status_of(end.result);
}

}  // namespace tecs::apps
