#pragma once
// The paper's longitudinal damper ("Damping of Oscillations"): each reel controls its
// segment's tension with a PD law tuned to that segment's longitudinal frequency, the
// derivative term giving a set fraction (90 %) of critical damping.
//
// Segment j joins bodies a and b (reduced mass mu = m_a m_b / (m_a + m_b)) with stiffness
// k = EA / l_0, so its longitudinal frequency is  w = sqrt(k / mu)  (the tidal 3 Omega^2 is
// 1e-4 of w^2 here and left out). The tension is T = k (L - l_0); the reel sets l_0 to
//
//   l_0 = l_ref + d,   d = -(2 zeta / w) (L' - l0'_others)
//
// so that T = k (L - l_ref) + (2 zeta k / w) L': a proportional term on the length and a
// derivative term, hauling in while the segment lengthens. Then  mu L'' = -k (L - l_ref) -
// (2 zeta k / w) L', i.e.  L'' + 2 zeta w L' + w^2 (L - l_ref) = 0: exactly zeta of critical.
// L' is the segment's length rate from navigation; l0'_others is the natural-length rate the
// feed-forward gives the segment (the crawler's and the reels' feed-forward the reel controller
// itself applied over the tick just ended: it owns the feed-forward, docs/architecture.md), so a
// commanded crawl is not damped away. (Estimating it as "measured reel rate minus my own command" feeds the reel's
// acceleration lag back through the gain 2 zeta/(w tau) ~ 400 and is unstable.) d goes back to zero whenever the segment stops
// stretching, so the damper pays out nothing net, whatever w does meanwhile. The reel is a
// rate actuator, so d is servoed: rate = (d - d_paid) / tau with tau = two control periods.
// The servo's lag adds damping to a pair this near critical (w tau = 0.05 would already give
// 0.95, w tau = 0.1 two real poles), so it must be fast: at 10 Hz, w tau is 0.005 on the lower
// tether and 0.022 on a 1 km Station–elevator segment (zeta ~0.91). At a control rate where
// w tau > 0.05 the mode is damped more than asked. w, k are recomputed every tick from the
// deployed length, so the gains follow the elevator.

namespace tecs::controllers {

//! Longitudinal frequency [rad/s] of a segment of stiffness EA/l_0 between reduced mass mu.
double longitudinal_frequency(double axial_stiffness_N, double deployed_length_m, double reduced_mass_kg);

class LongitudinalDamper {
 public:
  //! Servo time constant in control periods.
  static constexpr double kServoPeriods = 2.0;

  void reset() { paid_m_ = 0.0; }
  //! The damper's reel rate [m/s] for this tick. length_rate: L' from navigation [m/s];
  //! others_rate: dl_0/dt caused by commands other than this controller's [m/s].
  double update(double length_rate_m_per_s, double others_rate_m_per_s, double deployed_length_m, double axial_stiffness_N,
                double reduced_mass_kg, double damping_ratio, double dt_s);
  double paid_out_m() const { return paid_m_; }

 private:
  double paid_m_ = 0.0;  //!< d paid so far by this damper [m]
};

}  // namespace tecs::controllers
