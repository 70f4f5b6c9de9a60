#pragma once
// The whole system in one process, tick by tick: the plant, reel controllers and the crawler
// planner, exchanging the same signals the DDS processes exchange (core/signals.hpp), in the
// same order:
//   tick k: sensors(k) -> every reel controller(sensors(k), guidance(k)) -> its command(k)
//                      -> planner(sensors(k)) -> guidance(k+1)
//           plant applies the active controller's command(k) and steps k -> k+1.
// Guidance is planned one tick ahead, so there is none for tick 0. Several reel controllers may
// run, as in the stack (a hot standby, one swapped in at a tick): each computes every tick from
// the one it was activated on, and the plant applies the one active at that tick. Used by
// tests, sweeps and `tecs run`; the DDS stack must reproduce it bit for bit.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/plant/plant.hpp"

namespace tecs::loop {

class ClosedLoop {
 public:
  //! The first reel controller, source "reel-controller": the scenario's control.reel_controller
  //! unless controller_name is given. Planner "mht" when the scenario has a crawler.
  explicit ClosedLoop(const core::Scenario& scenario, const std::optional<std::string>& controller_name = std::nullopt);

  //! Another reel controller, implementation `name`, as source `source`, activated on the frame
  //! of tick from_tick and updated every tick from then on (as tecs-reel-controller
  //! --from-tick). Throws std::invalid_argument for a source already there or a tick passed.
  void add_controller(const std::string& source, const std::string& name, std::int64_t from_tick);
  //! From tick `tick` on, the plant applies `source`'s commands (as a tecs/HandoverRequest).
  void hand_over(std::int64_t tick, const std::string& source);

  //! One control tick.
  void step();
  bool finished() const { return plant_.tick() >= plant_.timing().ticks; }

  plant::Plant& plant() { return plant_; }
  const plant::Plant& plant() const { return plant_; }
  //! What the last step exchanged: the sensors of its tick, the guidance applied on it (none
  //! on tick 0 or without a planner), and the command the plant applied.
  const core::SensorFrame& last_sensors() const { return sensors_; }
  const core::Guidance* last_guidance() const { return applied_guidance_ ? &guidance_[1 - current_] : nullptr; }
  const core::ActuatorCommand& last_command() const;
  //! The source whose command the last step applied.
  const std::string& active_source() const { return active_; }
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

  plant::Plant plant_;
  std::size_t reference_body_;
  core::Scenario scenario_;
  std::vector<Controller> controllers_;
  std::vector<std::pair<std::int64_t, std::string>> handovers_;  // (tick, source), in tick order
  std::string active_ = "reel-controller";
  std::unique_ptr<controllers::CrawlerPlanner> planner_;
  core::SensorFrame sensors_;
  //! guidance_[current_]: for the tick the next step runs (planned on the one before); the
  //! other: the one the last step applied, then the planner's next.
  core::Guidance guidance_[2];
  int current_ = 0;
  bool have_guidance_ = false;     //!< guidance_[current_] holds the coming tick's
  bool applied_guidance_ = false;  //!< the last step applied guidance_
};

}  // namespace tecs::loop
