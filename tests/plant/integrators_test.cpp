// Integrators: measured convergence order of RK4 and ABM4, error control of Dormand–Prince.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tecs/plant/adams_bashforth_moulton4.hpp"
#include "tecs/plant/dormand_prince45.hpp"
#include "tecs/plant/leapfrog.hpp"
#include "tecs/plant/runge_kutta4.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

// x'' = -w^2 x: exact x = cos(w t).
class Oscillator final : public OdeSystem {
 public:
  explicit Oscillator(double w) : w_(w) {}
  void derivative(double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) const override {
    dx[0] = x[1];
    dx[1] = -w_ * w_ * x[0];
  }
  std::size_t position_elements() const override { return 1; }

 private:
  double w_;
};

double oscillator_error(Integrator& integrator, double t_end) {
  Oscillator osc(1.0);
  Eigen::VectorXd x(2);
  x << 1.0, 0.0;
  integrator.advance(osc, 0.0, t_end, x);
  return std::abs(x[0] - std::cos(t_end));
}

// Halving the step divides a 4th-order method's global error by 2^4 = 16: the measured order
// log2(e(h)/e(h/2)) must be 4 within 0.3 (higher-order terms at h = 0.1 rad).
TEST(Integrators, RungeKutta4IsFourthOrderOnAnOscillator) {
  RungeKutta4 coarse(0.1, 2), fine(0.05, 2);
  const double order = std::log2(oscillator_error(coarse, 20.0) / oscillator_error(fine, 20.0));
  EXPECT_NEAR(order, 4.0, 0.3);
}

TEST(Integrators, AdamsBashforthMoulton4IsFourthOrderOnAnOscillator) {
  AdamsBashforthMoulton4 coarse(0.05, 2), fine(0.025, 2);
  const double order = std::log2(oscillator_error(coarse, 20.0) / oscillator_error(fine, 20.0));
  EXPECT_NEAR(order, 4.0, 0.3);
}

// The leapfrog is second order: halving the step divides its global error by 4 (order 2
// within 0.3). It is symplectic: on x'' = -x it conserves exactly, at whole steps, the
// modified energy (v^2 + x^2 (1 - (w h)^2/4))/2, so over 1000 periods at w h = pi/6 its energy
// stays within E0 (w h)^2/4 / (1 - (w h)^2/4) of the start instead of drifting. A system that
// does not split into positions and velocities is refused.
TEST(Integrators, LeapfrogIsSecondOrderAndKeepsItsEnergy) {
  Leapfrog coarse(0.1, 2), fine(0.05, 2);
  const double order = std::log2(oscillator_error(coarse, 20.0) / oscillator_error(fine, 20.0));
  EXPECT_NEAR(order, 2.0, 0.3);
  Oscillator osc(1.0);
  const double h = 2.0 * core::kPi / 12.0;
  Leapfrog lf(h, 2);
  Eigen::VectorXd x(2);
  x << 1.0, 0.0;
  double worst = 0.0;
  for (int period = 0; period < 1000; ++period) {
    lf.advance(osc, period * 12 * h, (period + 1) * 12 * h, x);
    worst = std::max(worst, std::abs(0.5 * (x[0] * x[0] + x[1] * x[1]) - 0.5));
  }
  const double q = h * h / 4.0;
  EXPECT_LT(worst, 0.5 * q / (1.0 - q) * 1.001);
  class NoPositions final : public OdeSystem {
    void derivative(double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) const override { dy = -y; }
  } decay;
  Eigen::VectorXd y(1);
  y << 1.0;
  EXPECT_THROW(Leapfrog(0.1, 1).advance(decay, 0.0, 1.0, y), std::invalid_argument);
}

// The adaptive method meets its tolerance: with rtol = atol = 1e-10 the error after 20 rad is
// within a factor 100 of it (local control does not bound global error exactly), and it
// needs far fewer steps than RK4 at an error of that size.
TEST(Integrators, DormandPrinceMeetsItsTolerance) {
  DormandPrince45 dp(0.1, 1e-10, 1e-10, 2);
  EXPECT_LT(oscillator_error(dp, 20.0), 1e-8);
  EXPECT_GT(dp.stats().accepted_steps, 10);
  EXPECT_LT(dp.stats().accepted_steps, 1000);
}

// The free stepper's dense output is Dormand and Prince's 4th-order continuous extension: its
// local error inside a step is O(h^5), so halving h divides the error inside it by 2^5 = 32.
// Measured on y' = y^2, y(0) = 1 (exact 1/(1 - t)): one step of h = 0.1 and 0.05 (tolerances
// loose, so the step is the one asked for), read at 0.3 h; the order log2(e(h)/e(h/2)) within
// 0.5 of 5 (the next term at h = 0.1 is ~10 %). On a linear system the leading term vanishes
// and it reads 6. At the step's ends it gives the step's own states.
class Riccati final : public OdeSystem {
 public:
  void derivative(double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) const override { dy[0] = y[0] * y[0]; }
};

double inside_step_error(double h) {
  Riccati riccati;
  DormandPrince45 dp(10.0, 1.0, 1.0, 1);
  Eigen::VectorXd y(1);
  y << 1.0;
  FreeStepper& stepper = *dp.free_stepper();
  stepper.start_free(riccati, 0.0, y);
  stepper.free_step(riccati, h);
  EXPECT_DOUBLE_EQ(stepper.step_end_s(), h);
  Eigen::VectorXd inside(1);
  stepper.interpolate(0.3 * h, inside);
  return std::abs(inside[0] - 1.0 / (1.0 - 0.3 * h));
}

TEST(Integrators, DormandPrinceDenseOutputIsFifthOrderLocally) {
  const double order = std::log2(inside_step_error(0.1) / inside_step_error(0.05));
  EXPECT_NEAR(order, 5.0, 0.5);
}

TEST(Integrators, DormandPrinceDenseOutputMeetsTheStepsAtTheirEnds) {
  Oscillator osc(2.0);
  DormandPrince45 dp(0.3, 1e-8, 1e-8, 2);
  Eigen::VectorXd x(2), at(2);
  x << 1.0, 0.0;
  FreeStepper& stepper = *dp.free_stepper();
  stepper.start_free(osc, 0.0, x);
  for (int i = 0; i < 20; ++i) {
    stepper.free_step(osc, 1.0);
    stepper.interpolate(stepper.step_start_s(), at);
    EXPECT_NEAR((at - x).norm(), 0.0, 1e-15) << "step " << i;
    stepper.interpolate(stepper.step_end_s(), at);
    EXPECT_EQ((at - stepper.free_state()).norm(), 0.0);
    x = stepper.free_state();
  }
  EXPECT_NEAR(x[0], std::cos(2.0 * stepper.step_end_s()), 1e-6);
  EXPECT_THROW(stepper.interpolate(stepper.step_end_s() + 1.0, at), std::logic_error);
}

// RK4's order measured on the plant itself: the paper's four-mass chain with the elevator
// 100 m above the Station (longitudinal mode w = 0.35 rad/s, w h = 0.14 at h = 0.4 s), kicked
// so that longitudinal and lateral modes ring, over 200 s. Error of the elevator's position at
// h = 0.4 s and 0.2 s against a run at h = 0.05 s; order within 0.5 of 4 (measured 3.8: at
// w h = 0.14 the next term of the error is still ~10 %). The errors (1e-5, 1e-6 m) stand far
// above the rounding floor of ECI positions (~2e-8 m after 1000 steps, seen at h <= 0.05 s).
TEST(Integrators, RungeKutta4ConvergesAtFourthOrderOnThePlant) {
  auto final_position = [](double step_s) {
    core::Scenario sc = testing::paper_chain(200.0, 1.25, step_s);
    sc.segments[1].natural_length_m = 100.0;
    sc.initial.velocity_offsets_m_per_s["elevator"] = Eigen::Vector3d(0.2, 0.1, 0.05);
    Plant p(sc);
    testing::run_plant(p, [](const Plant&) {});
    return Eigen::Vector3d(p.model().position(p.state(), 2));
  };
  const Eigen::Vector3d reference = final_position(0.05);
  const double e_coarse = (final_position(0.4) - reference).norm();
  const double e_fine = (final_position(0.2) - reference).norm();
  EXPECT_NEAR(std::log2(e_coarse / e_fine), 4.0, 0.5) << e_coarse << " " << e_fine;
}

TEST(Integrators, FixedStepsMustFitTheInterval) {
  EXPECT_EQ(whole_steps(0.0, 0.1, 0.01), 10);
  EXPECT_THROW(whole_steps(0.0, 0.1, 0.03), std::invalid_argument);
}

}  // namespace
}  // namespace tecs::plant
