#pragma once
// The whole system in one process, tick by tick: the plant, reel controllers and the crawler
// planner, exchanging the same signals the DDS processes exchange (core/signals.hpp), in the
// same order, through the one tick engine the plant node drives (engine/tick_engine.hpp):
//   tick k: sensors(k) -> every reel controller(sensors(k), guidance(k)) -> its command(k)
//                      -> planner(sensors(k)) -> guidance(k+1)
//           the applied source's command(k) (engine::ControlAuthority) -> check or hold ->
//           the plant steps k -> k+1 -> a row every output interval.
// Guidance is planned one tick ahead, so there is none for tick 0. Several reel controllers may
// run, as in the stack (a hot standby, one swapped in at a tick): each computes every tick from
// the one it was activated on, and the plant applies the one active at that tick. Used by
// tests, sweeps and `tecs run`; the DDS stack reproduces it bit for bit.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/engine/control_authority.hpp"
#include "tecs/engine/tick_engine.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::loop {

class ClosedLoop {
 public:
  //! The first reel controller, source "reel-controller": the scenario's control.reel_controller
  //! unless controller_name is given. Planner "mht" when the scenario has a crawler. Rows go to
  //! `sink` (may be null) from engine().start() on, and its summary has the run's `handovers`.
  explicit ClosedLoop(const core::Scenario& scenario, const std::optional<std::string>& controller_name = std::nullopt,
                      engine::RunSink* sink = nullptr);

  //! Another reel controller, implementation `name`, as source `source`, activated on the frame
  //! of tick from_tick and updated every tick from then on (as tecs-reel-controller
  //! --from-tick). Throws std::invalid_argument for a source already there or a tick passed.
  void add_controller(const std::string& source, const std::string& name, std::int64_t from_tick);
  //! From tick `tick` on, the plant applies `source`'s commands (as a tecs/HandoverRequest).
  void hand_over(std::int64_t tick, const std::string& source) { authority_.request(source, tick); }

  //! One control tick.
  void step();
  bool finished() const { return engine_.done(); }

  plant::Plant& plant() { return plant_; }
  const plant::Plant& plant() const { return plant_; }
  engine::TickEngine& engine() { return engine_; }
  //! What the last step exchanged: the sensors of its tick, the guidance applied on it (none
  //! on tick 0 or without a planner), and the command the plant applied.
  const core::SensorFrame& last_sensors() const { return engine_.frame(); }
  const core::Guidance* last_guidance() const { return applied_guidance_ ? &guidance_[1 - current_] : nullptr; }
  const core::ActuatorCommand& last_command() const;
  //! The source whose command the last step applied.
  const std::string& active_source() const { return authority_.active(); }
  //! Every change of the applied source so far (summary.json's `handovers`).
  const std::vector<engine::Handover>& handovers() const { return authority_.handovers(); }
  controllers::ReelController& reel_controller() { return *controllers_.front().law; }
  controllers::CrawlerPlanner* crawler_planner() { return planner_.get(); }

 private:
  struct Controller {
    std::string source;
    std::unique_ptr<controllers::ReelController> law;
    std::int64_t from_tick = 0;
    core::ActuatorCommand command;
  };
  Controller* find(const std::string& source);
  const Controller& applied_controller(std::int64_t k);
  void update_controllers(std::int64_t k, std::int64_t period_ns);
  void apply_due_handover(std::int64_t k);

  plant::Plant plant_;
  engine::RunSink* sink_;
  engine::TickEngine engine_;
  engine::ControlAuthority authority_;
  core::Scenario scenario_;
  std::vector<Controller> controllers_;
  std::unique_ptr<controllers::CrawlerPlanner> planner_;
  //! guidance_[current_]: for the tick the next step runs (planned on the one before); the
  //! other: the one the last step applied, then the planner's next.
  core::Guidance guidance_[2];
  int current_ = 0;
  bool have_guidance_ = false;     //!< guidance_[current_] holds the coming tick's
  bool applied_guidance_ = false;  //!< the last step applied guidance_
};

}  // namespace tecs::loop
