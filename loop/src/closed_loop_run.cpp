#include "tecs/loop/closed_loop_run.hpp"

#include <stdexcept>

#include "tecs/engine/run_to_end.hpp"
#include "tecs/loop/closed_loop.hpp"

namespace tecs::loop {

double run_closed_loop_to_folder(const core::Scenario& scenario, const std::filesystem::path& dir,
                                 const std::optional<std::string>& controller_name) {
  engine::FolderSink sink(dir, scenario);
  ClosedLoop loop(scenario, controller_name, &sink);
  loop.engine().start();
  const engine::RunEnd end = engine::run_to_end(loop.engine(), [&] { loop.step(); });
  if (!end.result.ok()) throw std::runtime_error(end.result.text());
  return end.wall_s;
}

}  // namespace tecs::loop
