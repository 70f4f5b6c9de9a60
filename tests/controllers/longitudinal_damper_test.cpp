// The longitudinal damper law (longitudinal_damper.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "tecs/controllers/longitudinal_damper.hpp"

namespace tecs::controllers {
namespace {

// w = sqrt(EA / (l mu)): 10.5 km of Kevlar (EA = 61.6 kN) between 10 t and 306 t
// (mu = 9.68 t) rings at 0.0246 rad/s (3.9e-3 Hz, the paper's "10^-3 to 10^-2 Hz").
TEST(LongitudinalDamper, SegmentFrequency) {
  const double ea = 1.96e10 * M_PI * 1e-6;
  const double mu = 10e3 * 306e3 / 316e3;
  EXPECT_NEAR(longitudinal_frequency(ea, 10500.0, mu), 0.0246, 1e-4);
}

// The target is -(2 zeta / w) times the length rate not caused by others, reached by a servo
// of time constant two control periods: a segment lengthening at 0.1 m/s is hauled in toward
// -(2 * 0.9 / w) * 0.1 m, the first tick at target / (2 dt); a commanded payout of the same
// rate (the planner's) is left alone.
TEST(LongitudinalDamper, HaulsInWhileTheSegmentLengthens) {
  const double ea = 61575.0, l = 1000.0, mu = 4920.0, dt = 0.1;
  const double w = longitudinal_frequency(ea, l, mu);
  LongitudinalDamper d;
  const double target = -(2.0 * 0.9 / w) * 0.1;
  const double rate = d.update(0.1, 0.0, l, ea, mu, 0.9, dt);
  EXPECT_NEAR(rate, target / (2.0 * dt), 1e-12);
  EXPECT_LT(rate, 0.0);
  for (int k = 0; k < 2000; ++k) d.update(0.1, 0.0, l, ea, mu, 0.9, dt);
  EXPECT_NEAR(d.paid_out_m(), target, 1e-9);
  // Once the segment stops, what was hauled in is paid back: nothing net.
  for (int k = 0; k < 2000; ++k) d.update(0.0, 0.0, l, ea, mu, 0.9, dt);
  EXPECT_NEAR(d.paid_out_m(), 0.0, 1e-9);
  LongitudinalDamper commanded;
  EXPECT_EQ(commanded.update(0.1, 0.1, l, ea, mu, 0.9, dt), 0.0);
}

// The damping the law gives, measured on a mass on a spring that this test integrates itself
// (RK4, 1 ms steps, the damper updated every 0.1 s control tick as in the plant): a segment of
// stiffness k = EA/l0 between reduced mass mu, released 1 m long of its rest length, with the
// reel setting l0 = l_ref + d each tick. Continuous-time analysis (longitudinal_damper.hpp)
// gives zeta = 0.9 exactly; the servo's lag of two periods (w tau = 0.005 here) adds a little.
// A damped oscillator's overshoot is exp(-zeta pi / sqrt(1 - zeta^2)), so zeta follows from the
// measured overshoot: 0.89-0.93 passes (a gain off by a factor 2 gives 0.45 or ~1).
TEST(LongitudinalDamper, TheLoopHasNinetyPercentOfCriticalDamping) {
  const double ea = 61575.0, l_ref = 10500.0, mu = 9683.5, dt = 0.1, h = 1e-3;
  const double k = ea / l_ref;
  LongitudinalDamper d;
  double x = 1.0, v = 0.0;        // segment length minus rest length [m], its rate [m/s]
  double paid = 0.0, rate = 0.0;  // the reel's d and its rate
  double min_x = x;
  for (int tick = 0; tick < 20000; ++tick) {
    rate = d.update(v, 0.0, l_ref, ea, mu, 0.9, dt);
    for (int s = 0; s < 100; ++s) {
      auto accel = [&](double xx, double pp) { return -(k / mu) * (xx - pp); };
      // State (x, v, paid); paid moves at the commanded rate over the tick.
      const double k1x = v, k1v = accel(x, paid);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, paid + 0.5 * h * rate);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, paid + 0.5 * h * rate);
      const double k4x = v + h * k3v, k4v = accel(x + h * k3x, paid + h * rate);
      x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      paid += h * rate;
    }
    min_x = std::min(min_x, x);
  }
  ASSERT_LT(min_x, 0.0) << "no overshoot: overdamped";
  const double overshoot = -min_x / 1.0;
  const double ln = std::log(overshoot);
  const double zeta = -ln / std::sqrt(M_PI * M_PI + ln * ln);
  RecordProperty("zeta", std::to_string(zeta));
  EXPECT_GT(zeta, 0.89);
  EXPECT_LT(zeta, 0.93);
  EXPECT_NEAR(x, 0.0, 1e-6);     // settled
  EXPECT_NEAR(paid, 0.0, 1e-6);  // and the reel paid out nothing net
}

}  // namespace
}  // namespace tecs::controllers
