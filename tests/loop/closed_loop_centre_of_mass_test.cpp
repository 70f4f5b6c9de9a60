// Closed loop, in process: the lower reel holds the system's centre of mass at the Station
// (controllers/centre_of_mass_hold.hpp) without spoiling the longitudinal damping.
#include <gtest/gtest.h>

#include <cmath>

#include "lower_platform_release.hpp"
#include "second_order_fit.hpp"
#include "tecs/controllers/longitudinal_damper.hpp"
#include "tecs/core/radial_equilibrium.hpp"
#include "tecs/loop/closed_loop.hpp"
#include "test_systems.hpp"

namespace tecs::loop {
namespace {

double station_height_above_cm_m(const ClosedLoop& loop) {
  return -loop.plant().measure().bodies[1].position_cmrf_m.z();  // CMRF z points to the Earth
}

// The paper's chain started in equilibrium with its lower tether 30 m too long (the Station
// ~1 m above the CM), point-mass gravity, the paper's dampers and the hold at tau = 1e4 s.
// The hold's law makes delta' = -delta/tau, so delta(t) = delta_0 exp(-t/tau): checked at tau
// and 2 tau to 1 % of delta_0 (measured 0.3 % and 0.1 %: what the libration the reel's motion
// excites through Coriolis forces, and the quasi-static stretch, add to it).
TEST(CentreOfMassHoldLoop, TheStationsOffsetDecaysWithTheHoldsTimeConstant) {
  constexpr double kTau_s = 1e4;
  core::Scenario sc = testing::paper_chain(2.0 * kTau_s, 10.0, 0.1);
  *sc.segments[0].natural_length_m += 30.0;
  sc.control.centre_of_mass_hold = true;
  sc.control.centre_of_mass_time_constant_s = kTau_s;
  ClosedLoop loop(sc, "paper");
  const double delta_0 = station_height_above_cm_m(loop);
  ASSERT_GT(delta_0, 0.9);
  double at_tau = 0.0;
  while (!loop.finished()) {
    loop.step();
    if (loop.plant().tick() == static_cast<std::int64_t>(kTau_s * 10.0)) at_tau = station_height_above_cm_m(loop);
  }
  const double at_2tau = station_height_above_cm_m(loop);
  RecordProperty("delta_0_m", std::to_string(delta_0));
  RecordProperty("at_tau_over_delta_0", std::to_string(at_tau / delta_0));
  RecordProperty("at_2tau_over_delta_0", std::to_string(at_2tau / delta_0));
  EXPECT_NEAR(at_tau / delta_0, std::exp(-1.0), 0.01);
  EXPECT_NEAR(at_2tau / delta_0, std::exp(-2.0), 0.01);
}

// The hold's cost to the lower tether's damping: the release of closed_loop_damping_test (the
// lower platform pulled 1 m down, the tension's free response fitted by autoregression) with
// the hold on and off. The header's root locus moves the pair's real part by 1/(2 tau) whatever
// zeta is: the damping ratio falls by 1/(2 w tau), 0.0081 at tau = 2500 s (the exact cubic
// gives 0.0082 at zeta 0.9 and 0.3). Measured as the difference of the two fits, at zeta = 0.3
// where a fit resolves a mode to 1e-4 in 600 s (at 0.9 the mode is gone in one cycle and
// order-4 to -8 fits scatter by 0.01 between themselves); within 0.001, an eighth of the effect.
double lower_tether_damping_ratio(bool hold, double tau_s) {
  core::Scenario sc = testing::paper_chain(600.0, 10.0, 0.1);
  sc.control.damping_ratio = 0.3;
  sc.control.in_plane_damping = false;
  sc.control.centre_of_mass_hold = hold;
  sc.control.centre_of_mass_time_constant_s = tau_s;
  ClosedLoop loop(sc, "paper");
  const std::vector<double> samples = testing::release_lowest_body(loop, 1.0, 10);  // 1 m further from the Station
  const double w = controllers::longitudinal_frequency(core::axial_stiffness(sc.segments[0].material), 10500.0, 10e3 * 321e3 / 331e3);
  return testing::mode_nearest(samples, 1.0, w, 6).damping_ratio;
}

TEST(CentreOfMassHoldLoop, TakesOnlyWhatTheRootLocusSaysFromTheDamping) {
  constexpr double kTau_s = 2500.0;
  const double ea = core::axial_stiffness(testing::paper_chain(1.0, 10.0, 0.1).segments[0].material);
  const double w = controllers::longitudinal_frequency(ea, 10500.0, 10e3 * 321e3 / 331e3);
  const double off = lower_tether_damping_ratio(false, kTau_s);
  const double on = lower_tether_damping_ratio(true, kTau_s);
  RecordProperty("zeta_off", std::to_string(off));
  RecordProperty("zeta_on", std::to_string(on));
  EXPECT_NEAR(on - off, -1.0 / (2.0 * w * kTau_s), 0.001);
}

// The counterweighted Coriolis offsets still damp the libration: 2 deg in plane, the hold on,
// falls below 10 % of itself in the second orbit as without it (closed_loop_damping_test).
TEST(CentreOfMassHoldLoop, LibrationIsStillDamped) {
  core::Scenario sc = testing::paper_chain(2.0 * 5615.0, 10.0, 0.1);
  sc.initial.libration_in_plane_rad = 2.0 * core::kDegToRad;
  sc.initial.centre_of_mass_at_station = true;
  sc.control.centre_of_mass_hold = true;
  ClosedLoop loop(sc, "paper");
  double largest = 0.0, largest_height_m = 0.0;
  while (!loop.finished()) {
    loop.step();
    largest_height_m = std::max(largest_height_m, std::abs(station_height_above_cm_m(loop)));
    if (loop.plant().time_s() > 5615.0) largest = std::max(largest, std::abs(loop.plant().measure().geometry.libration_in_plane_rad));
  }
  RecordProperty("second_orbit_max_deg", std::to_string(largest / core::kDegToRad));
  RecordProperty("largest_station_height_m", std::to_string(largest_height_m));
  EXPECT_LT(largest, 0.1 * 2.0 * core::kDegToRad);
}

}  // namespace
}  // namespace tecs::loop
