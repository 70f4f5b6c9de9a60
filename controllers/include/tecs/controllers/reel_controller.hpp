#pragma once
// The one interface of a reel controller, with its lifecycle (ros2_control style):
//   configure(scenario) -> activate(first sensor frame) -> update(time, period, sensors)* -> deactivate()
// An update outside that order, or on a bad sensor frame, throws ControlError; a command is
// never made from bad input. Implementations are chosen by name (make_reel_controller).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"

namespace tecs::controllers {

class ReelController {
 public:
  virtual ~ReelController() = default;
  virtual std::string name() const = 0;

  void configure(const core::Scenario& scenario);
  void activate(const core::SensorFrame& first);
  core::ReelCommand update(std::int64_t time_ns, std::int64_t period_ns, const core::SensorFrame& sensors);
  void deactivate();
  bool active() const { return state_ == State::active; }

 protected:
  virtual void on_configure(const core::Scenario& scenario) = 0;
  virtual void on_activate(const core::SensorFrame& first) = 0;
  //! The sensors are already checked (sizes, finite values).
  virtual core::ReelCommand on_update(double period_s, const core::SensorFrame& sensors) = 0;
  const core::Scenario& scenario() const { return scenario_; }

 private:
  enum class State { unconfigured, configured, active };
  State state_ = State::unconfigured;
  core::Scenario scenario_;
  ChainParameters chain_;  // of scenario_, for checking each frame
};

//! "paper": the paper's laws (PD tension dampers tuned to each segment, Coriolis damping of
//!          theta and epsilon_I), obeying control.longitudinal_damping / in_plane_damping.
//! "passive": each reel emulates a passive spring-dashpot unit in series with its tether,
//!          fixed at the initial configuration (the paper's passive alternative).
//! "none": commands nothing (open loop).
std::unique_ptr<ReelController> make_reel_controller(const std::string& name);
std::vector<std::string> reel_controller_names();

}  // namespace tecs::controllers
