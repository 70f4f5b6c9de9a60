#include <cmath>
#include <stdexcept>
#include <string>

#include "tecs/plant/adams_bashforth_moulton4.hpp"
#include "tecs/plant/dormand_prince45.hpp"
#include "tecs/plant/leapfrog.hpp"
#include "tecs/plant/runge_kutta4.hpp"

namespace tecs::plant {

std::int64_t whole_steps(double t0_s, double t1_s, double step_s) {
  const double count = (t1_s - t0_s) / step_s;
  const auto n = static_cast<std::int64_t>(std::llround(count));
  if (n < 1 || std::abs(count - static_cast<double>(n)) > 1e-6) {
    throw std::invalid_argument("integrator: interval " + std::to_string(t1_s - t0_s) + " s is not a whole number of steps of " +
                                std::to_string(step_s) + " s");
  }
  return n;
}

std::unique_ptr<Integrator> make_integrator(const core::IntegratorSettings& s, std::size_t state_size) {
  using Method = core::IntegratorSettings::Method;
  switch (s.method) {
    case Method::rk4:
      return std::make_unique<RungeKutta4>(s.step_s, state_size);
    case Method::dopri45:
      return std::make_unique<DormandPrince45>(s.step_s, s.relative_tolerance, s.absolute_tolerance_m, state_size);
    case Method::abm4:
      return std::make_unique<AdamsBashforthMoulton4>(s.step_s, state_size);
    case Method::leapfrog:
      return std::make_unique<Leapfrog>(s.step_s, state_size);
  }
  throw std::invalid_argument("make_integrator: unknown method");
}

}  // namespace tecs::plant
