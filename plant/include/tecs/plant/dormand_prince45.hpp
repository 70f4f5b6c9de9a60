#pragma once
// Adaptive embedded Runge–Kutta: Dormand–Prince 5(4) with first-same-as-last, local
// extrapolation (the 5th-order solution is kept) and a standard step controller:
//
//   err = RMS_i( (x5_i - x4_i) / (atol + rtol max(|x_i|, |x5_i|)) ),  accept when err <= 1,
//   h_new = h * clamp(0.9 err^(-1/5), 0.2, 5).
//
// Two ways to run it. advance() goes from tick to tick, its last step shortened to land on
// the tick (the plant under control). As a FreeStepper it steps on its own and gives the
// state inside a step by Dormand and Prince's 4th-order continuous extension (Hairer, Nørsett
// and Wanner, Solving ODEs I, II.6): with theta = (t - t_n)/h,
//
//   x(theta) = x_n + theta (D + (1-theta) (B + theta (C + (1-theta) E)))
//   D = x_{n+1} - x_n,  B = h k1 - D,  C = D - h k7 - B,  E = h sum_i d_i k_i,
//
// exact at both ends, with the derivatives k1 and k7 there, and accurate to O(h^5) inside.

#include "tecs/plant/ode.hpp"

namespace tecs::plant {

class DormandPrince45 final : public Integrator, public FreeStepper {
 public:
  DormandPrince45(double initial_step_s, double relative_tolerance, double absolute_tolerance, std::size_t state_size);
  void advance(const OdeSystem& system, double t0_s, double t1_s, Eigen::VectorXd& x) override;
  void reset() override { have_fsal_ = false; }
  std::string name() const override { return "dopri45"; }
  FreeStepper* free_stepper() override { return this; }

  void start_free(const OdeSystem& system, double t_s, const Eigen::VectorXd& x) override;
  void free_step(const OdeSystem& system, double max_step_s) override;
  double step_start_s() const override { return free_start_s_; }
  double step_end_s() const override { return free_end_s_; }
  const Eigen::VectorXd& free_state() const override { return free_x_; }
  void interpolate(double t_s, Eigen::VectorXd& x) const override;

 private:
  //! One try of a step h from (t, x) with k_[0] = f(t, x): fills k_[1..6] and x5_; returns
  //! the error norm (accept when <= 1).
  double attempt(const OdeSystem& system, double t, double h, const Eigen::VectorXd& x);
  //! The step factor for the next try after an error norm.
  static double step_factor(double error);
  void count_accepted(double h);
  //! After a rejected try: the smaller step, or an error when it is below any use.
  void shrink(double error, double h, double t, double span);

  double step_s_;
  double rtol_;
  double atol_;
  bool have_fsal_ = false;
  double fsal_t_s_ = 0.0;
  Eigen::VectorXd k_[7];
  Eigen::VectorXd tmp_, x5_, err_;
  // Free running: the state at the end of the last accepted step, and that step's dense output.
  double free_start_s_ = 0.0, free_end_s_ = 0.0;
  Eigen::VectorXd free_x_;
  Eigen::VectorXd dense_x0_, dense_d_, dense_b_, dense_c_, dense_e_;
};

}  // namespace tecs::plant
