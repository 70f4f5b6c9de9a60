#include "tecs/plant/adams_bashforth_moulton4.hpp"

namespace tecs::plant {

AdamsBashforthMoulton4::AdamsBashforthMoulton4(double step_s, std::size_t state_size) : step_s_(step_s), starter_(step_s, state_size) {
  const auto n = static_cast<Eigen::Index>(state_size);
  for (auto& f : f_) f.resize(n);
  predicted_.resize(n);
  f_predicted_.resize(n);
}

void AdamsBashforthMoulton4::advance(const OdeSystem& system, double t0_s, double t1_s, Eigen::VectorXd& x) {
  const std::int64_t n = whole_steps(t0_s, t1_s, step_s_);
  const double h = (t1_s - t0_s) / static_cast<double>(n);
  if (history_ > 0 && last_t_s_ != t0_s) history_ = 0;  // not a continuation: restart
  if (history_ == 0) {
    system.derivative(t0_s, x, f_[0]);
    ++stats_.derivative_evaluations;
    newest_ = 0;
    history_ = 1;
  }
  auto at = [this](int age) -> Eigen::VectorXd& { return f_[static_cast<std::size_t>((newest_ - age + 4) % 4)]; };
  for (std::int64_t i = 0; i < n; ++i) {
    const double t = t0_s + static_cast<double>(i) * h;
    const int next = (newest_ + 1) % 4;
    if (history_ < 4) {
      starter_.step(system, t, h, x);
      stats_.derivative_evaluations += 4;
    } else {
      predicted_ = x + (h / 24.0) * (55.0 * at(0) - 59.0 * at(1) + 37.0 * at(2) - 9.0 * at(3));
      system.derivative(t + h, predicted_, f_predicted_);
      x += (h / 24.0) * (9.0 * f_predicted_ + 19.0 * at(0) - 5.0 * at(1) + at(2));
      ++stats_.derivative_evaluations;
    }
    system.derivative(t + h, x, f_[static_cast<std::size_t>(next)]);
    ++stats_.derivative_evaluations;
    newest_ = next;
    if (history_ < 4) ++history_;
    ++stats_.accepted_steps;
  }
  last_t_s_ = t1_s;
}

}  // namespace tecs::plant
