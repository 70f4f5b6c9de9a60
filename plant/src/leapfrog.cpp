#include "tecs/plant/leapfrog.hpp"

#include <stdexcept>
#include <string>

namespace tecs::plant {

Leapfrog::Leapfrog(double step_s, std::size_t state_size) : step_s_(step_s), derivative_(static_cast<Eigen::Index>(state_size)) {}

void Leapfrog::advance(const OdeSystem& system, double t0_s, double t1_s, Eigen::VectorXd& x) {
  const auto p = static_cast<Eigen::Index>(system.position_elements());
  if (p == 0 || 2 * p > x.size()) {
    throw std::invalid_argument("leapfrog: the system does not split into positions and their velocities");
  }
  const Eigen::Index others = x.size() - 2 * p;
  const std::int64_t n = whole_steps(t0_s, t1_s, step_s_);
  const double h = (t1_s - t0_s) / static_cast<double>(n);
  if (!have_derivative_ || derivative_t_s_ != t0_s) {
    system.derivative(t0_s, x, derivative_);
    ++stats_.derivative_evaluations;
  }
  for (std::int64_t i = 0; i < n; ++i) {
    const double t = t0_s + static_cast<double>(i + 1) * h;
    x.segment(p, p) += (0.5 * h) * derivative_.segment(p, p);  // kick
    others_start_ = x.tail(others);
    others_rate_ = derivative_.tail(others);
    x.tail(others) += h * others_rate_;  // Heun's predictor
    x.head(p) += h * x.segment(p, p);    // drift
    system.derivative(t, x, derivative_);
    x.segment(p, p) += (0.5 * h) * derivative_.segment(p, p);                                // kick
    x.tail(others) = others_start_ + (0.5 * h) * (others_rate_ + derivative_.tail(others));  // Heun's corrector
    ++stats_.derivative_evaluations;
    ++stats_.accepted_steps;
  }
  have_derivative_ = true;
  derivative_t_s_ = t1_s;
}

}  // namespace tecs::plant
