#pragma once
// Leapfrog (velocity Verlet, kick-drift-kick) with a fixed step, for a system whose state
// starts with P positions followed by their P velocities (OdeSystem::position_elements; the
// chain: P = 3N), then any other states (the chain's temperatures):
//
//   kick:  v += h/2 a(t, x)
//   drift: r += h v                      on the half-kicked velocities
//          q += h q'(t, x)               the others: Heun's predictor
//   kick:  v += h/2 a(t + h, x)          at the new positions
//          q = q_0 + h/2 (q'_0 + q'_1)   Heun's corrector (second order, as the rest)
//
// One derivative evaluation a step (the step's last is the next one's first, also across
// control ticks, as dopri45 and abm4 carry theirs). Second order and symplectic for forces of
// position: energy errors stay bounded instead of drifting. Forces of velocity (drag, Kelvin-
// Voigt damping) are taken at the half-kicked velocities, an O(h) error on terms that are
// small here. Stable on an oscillation while omega h < 2; its worth is the chain with beads,
// whose stiff links bound the step (plant/bead_links.hpp): one evaluation a step against
// RK4's four.

#include "tecs/plant/ode.hpp"

namespace tecs::plant {

class Leapfrog final : public Integrator {
 public:
  Leapfrog(double step_s, std::size_t state_size);
  void advance(const OdeSystem& system, double t0_s, double t1_s, Eigen::VectorXd& x) override;
  void reset() override { have_derivative_ = false; }
  std::string name() const override { return "leapfrog"; }

 private:
  double step_s_;
  Eigen::VectorXd derivative_;
  Eigen::VectorXd others_start_, others_rate_;  //!< Heun's q_0 and q'_0 within a step
  bool have_derivative_ = false;
  double derivative_t_s_ = 0.0;
};

}  // namespace tecs::plant
