#include "tecs/plant/dormand_prince45.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tecs::plant {

namespace {
// Dormand & Prince (1980) coefficients, by the Butcher tableau's own names (c_i, a_ij, b_i).
// NOLINTBEGIN(readability-identifier-naming)
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
// Differences between the 5th- and 4th-order weights.
constexpr double e1 = b1 - 5179.0 / 57600, e3 = b3 - 7571.0 / 16695, e4 = b4 - 393.0 / 640, e5 = b5 - (-92097.0 / 339200),
                 e6 = b6 - 187.0 / 2100, e7 = -1.0 / 40;
// Dense output weights d_i of the continuous extension (Hairer, Nørsett and Wanner, II.6).
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0, d4 = -10690763975.0 / 1880347072.0,
                 d5 = 701980252875.0 / 199316789632.0, d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
// NOLINTEND(readability-identifier-naming)
constexpr double kMinStepFraction = 1e-12;  // of the interval: below this the problem is not integrable
}  // namespace

DormandPrince45::DormandPrince45(double initial_step_s, double relative_tolerance, double absolute_tolerance, std::size_t state_size)
    : step_s_(initial_step_s), rtol_(relative_tolerance), atol_(absolute_tolerance) {
  const auto n = static_cast<Eigen::Index>(state_size);
  for (auto& k : k_) k.resize(n);
  for (auto* v : {&tmp_, &x5_, &err_, &free_x_, &dense_x0_, &dense_d_, &dense_b_, &dense_c_, &dense_e_}) v->resize(n);
}

double DormandPrince45::attempt(const OdeSystem& system, double t, double h, const Eigen::VectorXd& x) {
  tmp_ = x + h * a21 * k_[0];
  system.derivative(t + c2 * h, tmp_, k_[1]);
  tmp_ = x + h * (a31 * k_[0] + a32 * k_[1]);
  system.derivative(t + c3 * h, tmp_, k_[2]);
  tmp_ = x + h * (a41 * k_[0] + a42 * k_[1] + a43 * k_[2]);
  system.derivative(t + c4 * h, tmp_, k_[3]);
  tmp_ = x + h * (a51 * k_[0] + a52 * k_[1] + a53 * k_[2] + a54 * k_[3]);
  system.derivative(t + c5 * h, tmp_, k_[4]);
  tmp_ = x + h * (a61 * k_[0] + a62 * k_[1] + a63 * k_[2] + a64 * k_[3] + a65 * k_[4]);
  system.derivative(t + h, tmp_, k_[5]);
  x5_ = x + h * (b1 * k_[0] + b3 * k_[2] + b4 * k_[3] + b5 * k_[4] + b6 * k_[5]);
  system.derivative(t + h, x5_, k_[6]);
  stats_.derivative_evaluations += 6;
  err_ = h * (e1 * k_[0] + e3 * k_[2] + e4 * k_[3] + e5 * k_[4] + e6 * k_[5] + e7 * k_[6]);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double scale = atol_ + rtol_ * std::max(std::abs(x[i]), std::abs(x5_[i]));
    const double r = err_[i] / scale;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double DormandPrince45::step_factor(double error) { return std::clamp(0.9 * std::pow(std::max(error, 1e-10), -0.2), 0.2, 5.0); }

void DormandPrince45::count_accepted(double h) {
  ++stats_.accepted_steps;
  if (stats_.smallest_step_s == 0.0 || h < stats_.smallest_step_s) stats_.smallest_step_s = h;
}

void DormandPrince45::shrink(double error, double h, double t, double span) {
  ++stats_.rejected_steps;
  step_s_ = h * step_factor(error);
  if (step_s_ < kMinStepFraction * std::max(span, 1.0)) {
    throw std::runtime_error("dopri45: step size fell to " + std::to_string(step_s_) + " s at t = " + std::to_string(t) +
                             " s; the tolerances cannot be met");
  }
}

void DormandPrince45::advance(const OdeSystem& system, double t0_s, double t1_s, Eigen::VectorXd& x) {
  double t = t0_s;
  const double span = t1_s - t0_s;
  if (!have_fsal_ || fsal_t_s_ != t) {
    system.derivative(t, x, k_[0]);
    ++stats_.derivative_evaluations;
  }
  while (t < t1_s) {
    const double h = std::min(step_s_, t1_s - t);
    const bool last = (h >= t1_s - t);
    const double error = attempt(system, t, h, x);
    if (error > 1.0) {
      shrink(error, h, t, span);
      continue;
    }
    t = last ? t1_s : t + h;
    x.swap(x5_);
    k_[0].swap(k_[6]);
    count_accepted(h);
    if (!last)
      step_s_ = h * step_factor(error);
    else
      step_s_ = std::max(step_s_, h * step_factor(error));  // a short last step must not shrink the next
  }
  have_fsal_ = true;
  fsal_t_s_ = t1_s;
}

void DormandPrince45::start_free(const OdeSystem& system, double t_s, const Eigen::VectorXd& x) {
  free_x_ = x;
  free_start_s_ = free_end_s_ = t_s;
  system.derivative(t_s, free_x_, k_[0]);
  ++stats_.derivative_evaluations;
  have_fsal_ = false;  // advance() starts afresh after a free run
}

void DormandPrince45::free_step(const OdeSystem& system, double max_step_s) {
  const double t = free_end_s_;
  for (;;) {
    const double h = std::min(step_s_, max_step_s);
    const double error = attempt(system, t, h, free_x_);
    if (error > 1.0) {
      shrink(error, h, t, h);
      continue;
    }
    // The continuous extension of this step, from k1 = k_[0] and k7 = k_[6].
    dense_x0_ = free_x_;
    dense_d_ = x5_ - free_x_;
    dense_b_ = h * k_[0] - dense_d_;
    dense_c_ = dense_d_ - h * k_[6] - dense_b_;
    dense_e_ = h * (d1 * k_[0] + d3 * k_[2] + d4 * k_[3] + d5 * k_[4] + d6 * k_[5] + d7 * k_[6]);
    free_x_.swap(x5_);
    k_[0].swap(k_[6]);
    count_accepted(h);
    step_s_ = h * step_factor(error);
    free_start_s_ = t;
    free_end_s_ = t + h;
    return;
  }
}

void DormandPrince45::interpolate(double t_s, Eigen::VectorXd& x) const {
  const double h = free_end_s_ - free_start_s_;
  if (h <= 0.0 || t_s < free_start_s_ || t_s > free_end_s_) {
    throw std::logic_error("dopri45: interpolation at t = " + std::to_string(t_s) + " s outside the last step [" +
                           std::to_string(free_start_s_) + ", " + std::to_string(free_end_s_) + "] s");
  }
  if (t_s == free_end_s_) {
    x = free_x_;
    return;
  }
  const double theta = (t_s - free_start_s_) / h;
  const double theta1 = 1.0 - theta;
  x = dense_x0_ + theta * (dense_d_ + theta1 * (dense_b_ + theta * (dense_c_ + theta1 * dense_e_)));
}

}  // namespace tecs::plant
