#pragma once
// The plant simulator: the chain model, its actuators and an integrator, advanced one control
// tick at a time. It holds the last command until a new one is applied. No DDS here: the
// same object runs in-process (tests, sweeps, benchmarks) and behind tecs-plant.
//
// Time is integer nanoseconds; tick k starts at k * control_period_ns.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tecs/core/scenario.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/plant/actuator_set.hpp"
#include "tecs/plant/bead_links.hpp"
#include "tecs/plant/chain_model.hpp"
#include "tecs/plant/environment_model.hpp"
#include "tecs/plant/initial_state.hpp"
#include "tecs/plant/measurements.hpp"
#include "tecs/plant/ode.hpp"
#include "tecs/plant/terminator_events.hpp"

namespace tecs::plant {

//! The scenario's control timing (core/timing.hpp), the one every node computes.
using Timing = core::Timing;

class Plant {
 public:
  explicit Plant(const core::Scenario& scenario);

  //! Commands for the next ticks (held until replaced).
  void apply(const ActuatorCommands& commands) { commands_ = commands; }
  //! Advances one control tick.
  void step();
  //! Advances to the start of tick `tick` without stopping at the ticks between (`tecs sim`,
  //! where nothing commands the plant): the integrator's free stepper takes steps of its own
  //! size, at most kMaxFreeStep_s, the state at `tick` comes from its dense output, and the
  //! terminator crossings are located inside the steps. Needs a method with a free stepper
  //! (dopri45), the actuators at rest under the held command and the density evaluated at every
  //! stage (environment.density_update: evaluation, as a held density is held for a tick);
  //! throws std::logic_error naming what is missing. step() may follow: it restarts per tick.
  void run_free_to(std::int64_t tick);
  //! Longest free step [s]: the terminator watch needs samples within 21 deg of orbit (327 s
  //! at 450 km) behind the terminator plane (terminator_events.hpp); 60 s keeps 5x from it.
  static constexpr double kMaxFreeStep_s = 60.0;

  std::int64_t tick() const { return tick_; }
  std::int64_t time_ns() const { return tick_ * timing_.control_period_ns; }
  double time_s() const;
  const Timing& timing() const { return timing_; }
  //! Per scenario body and segment (with beads, collapsed: bead_links.hpp).
  Measurements measure() const;

  const core::Scenario& scenario() const { return scenario_; }
  //! The chain integrated: with beads, per node (bodies and beads) and link.
  const ChainModel& model() const { return *model_; }
  const core::BeadChain& beads() const { return beads_; }
  ChainModel& model() { return *model_; }
  const ActuatorSet& actuators() const { return *actuators_; }
  const Integrator& integrator() const { return *integrator_; }
  const RadialEquilibrium& initial_equilibrium() const { return initial_.equilibrium; }
  const EnvironmentModel& environment() const { return *environment_; }
  //! Terminator crossings of the CM so far, oldest first.
  const std::vector<TerminatorEvent>& terminator_events() const { return terminator_.events(); }
  const Eigen::VectorXd& state() const { return state_; }
  //! Replaces the state (tests that start from a hand-made configuration).
  void set_state(const Eigen::VectorXd& state);

 private:
  Eigen::Vector3d center_of_mass_m(const Eigen::VectorXd& x) const;
  //! Samples the CM's shadow margins for the terminator events (behind the terminator plane only).
  void watch_terminator(double t_s);
  //! environment.density_update `tick`: the drag's densities at the current state, held over
  //! the tick that starts here (ChainModel::hold_environment).
  void hold_environment();
  //! run_free_to's checks, and its start from the current state.
  FreeStepper& start_free_run();
  //! The terminator watch from watched_to_s_ to t_s, inside the free stepper's last step.
  void watch_terminator_free(const FreeStepper& stepper, double t_s);
  void check_finite(const Eigen::VectorXd& x) const;

  core::Scenario scenario_;
  core::BeadChain beads_;  //!< the chain the model integrates (the scenario itself without beads)
  Timing timing_;
  InitialState initial_;
  std::shared_ptr<const EnvironmentModel> environment_;
  std::unique_ptr<ChainModel> model_;
  std::unique_ptr<ActuatorSet> actuators_;
  std::unique_ptr<LinkLengths> link_lengths_;  //!< with beads: the actuators' lengths per link
  std::unique_ptr<Integrator> integrator_;
  Eigen::VectorXd state_;
  ActuatorCommands commands_;
  std::int64_t tick_ = 0;
  TerminatorWatch terminator_;
  bool free_running_ = false;    //!< the free stepper holds the state (ahead of state_)
  double watched_to_s_ = 0.0;    //!< the terminator watch's last sample while free running [s]
  Eigen::VectorXd free_sample_;  //!< a state interpolated for the watch
};

//! Builds the chain model of a scenario: bodies, segments with EA, the J2 switch, and the
//! environment models the scenario turns on (drag and tether drag as one AerodynamicDrag
//! force, the Eq. (2) RadiativeHeating), all reading `environment` (built from the scenario
//! when null). The model holds nothing by itself: Plant applies environment.density_update
//! (ChainModel::hold_environment at each tick's start).
std::unique_ptr<ChainModel> make_chain_model(const core::Scenario& scenario, std::shared_ptr<const EnvironmentModel> environment = nullptr);

}  // namespace tecs::plant
