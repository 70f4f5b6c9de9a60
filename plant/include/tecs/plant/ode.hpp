#pragma once
// A first-order ODE system dx/dt = f(t, x), and the interface of the integrators that advance
// it (fixed-step RK4, adaptive Dormand–Prince 5(4), Adams–Bashforth–Moulton 4 PECE), and
// the free-running stepper an adaptive method offers across control ticks.

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "tecs/core/scenario.hpp"

namespace tecs::plant {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  //! dx/dt at time t_s [s] for state x.
  virtual void derivative(double t_s, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) const = 0;
  //! P when the state starts with P positions followed by their P velocities (dr/dt = v), for
  //! the leapfrog; 0 otherwise.
  virtual std::size_t position_elements() const { return 0; }
};

struct IntegratorStats {
  std::int64_t accepted_steps = 0;
  std::int64_t rejected_steps = 0;
  std::int64_t derivative_evaluations = 0;
  double smallest_step_s = 0.0;  //!< adaptive only: the smallest accepted step so far [s]
};

//! An integrator that can also run free of the control ticks: steps of its own size, and the
//! state anywhere inside its last accepted step by dense (interpolated) output. For a plant
//! that nothing commands between its outputs (`tecs sim`).
class FreeStepper {
 public:
  virtual ~FreeStepper() = default;
  //! Starts from x at t_s; any step in hand is forgotten.
  virtual void start_free(const OdeSystem& system, double t_s, const Eigen::VectorXd& x) = 0;
  //! One accepted step of at most max_step_s [s] (rejected tries are retried inside).
  virtual void free_step(const OdeSystem& system, double max_step_s) = 0;
  //! The last accepted step spans [step_start_s(), step_end_s()]; before any step both are
  //! the start time.
  virtual double step_start_s() const = 0;
  virtual double step_end_s() const = 0;
  //! The state at step_end_s().
  virtual const Eigen::VectorXd& free_state() const = 0;
  //! The state at t_s inside the last accepted step, by the method's dense output.
  virtual void interpolate(double t_s, Eigen::VectorXd& x) const = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  //! Advances x from t0_s to t1_s (the plant calls it once per control tick).
  virtual void advance(const OdeSystem& system, double t0_s, double t1_s, Eigen::VectorXd& x) = 0;
  //! Forgets any history (multistep methods restart after a discontinuity).
  virtual void reset() {}
  virtual std::string name() const = 0;
  //! Its free-running stepper, or null for a method that only steps tick by tick.
  virtual FreeStepper* free_stepper() { return nullptr; }
  const IntegratorStats& stats() const { return stats_; }

 protected:
  IntegratorStats stats_;
};

//! The integrator the scenario names, for a state of state_size elements.
std::unique_ptr<Integrator> make_integrator(const core::IntegratorSettings& settings, std::size_t state_size);

//! Number of fixed steps of step_s in [t0, t1]; throws when they do not fit a whole number.
std::int64_t whole_steps(double t0_s, double t1_s, double step_s);

}  // namespace tecs::plant
