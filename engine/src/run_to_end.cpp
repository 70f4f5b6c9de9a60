#include "tecs/engine/run_to_end.hpp"

#include <chrono>
#include <exception>

namespace tecs::engine {

RunEnd run_to_end(TickEngine& engine, const std::function<void()>& tick, const std::function<bool()>& stop, Progress* progress) {
  const auto start = std::chrono::steady_clock::now();
  auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  RunEnd end;
  try {
    while (!engine.done()) {
      if (stop && stop()) {
        end.result = core::RunResult::interrupted(engine.tick());
        break;
      }
      tick();
      if (progress && engine.wrote_row()) progress->update(engine.plant().time_s(), wall_s());
    }
  } catch (const std::exception& e) {
    end.result = core::RunResult::failed(e.what());
  }
  if (progress) progress->finish();
  end.wall_s = wall_s();
  engine.finish(end.wall_s, end.result);
  return end;
}

}  // namespace tecs::engine
