#pragma once
// The modified hyperbolic tangent (MHT) law of the elevator's travel, Eqs. (3a)-(3c) and (4)
// of the paper ("Elevator's Control"), for a total travel D = |Delta l_cT|:
//
//   D' = chi D (acceleration + deceleration),  D'' = (1 - chi) D (constant speed)      Eq. (4)
//   t < t_A:          x = D' tanh^g(a t)                                               Eq. (3a)
//   t_A <= t < t_B:   x = D' tanh^g(a t_A) + D'' (t - t_A)/(t_B - t_A)                 Eq. (3b)
//   t_B <= t <= t_s:  x = D' tanh^g(a [t - (t_B - t_A)]) + D''                         Eq. (3c)
//
// Closed forms derived here (u = tanh(a t)):
//   speed  x' = D' g a u^(g-1) (1 - u^2)
//   accel  x'' = D' g a^2 u^(g-2) (1 - u^2) [(g-1)(1 - u^2) - 2 u^2]
//   t_A, where x'' = 0 and the speed is greatest:  u_A^2 = (g-1)/(g+1),  t_A = atanh(u_A)/a
//   v_max = D' g a u_A^(g-1) (1 - u_A^2)
//   t_B = t_A + D''/v_max   (so the speed is continuous at t_A and t_B, the acceleration zero)
//   t_s, the cut-off sigma short of D:  tanh^g(a [t_s - (t_B - t_A)]) = 1 - sigma/D'
// For the paper's crawl (D = 4 km, a = 1e-3 1/s, g = 4, chi = 0.2): t_A = 1031.7 s,
// v_max = 0.595 m/s. After t_s the travel holds at D - sigma. Travel of either sign.

namespace tecs::controllers {

struct MhtParameters {
  double alpha_per_s = 1e-3;  //!< rate parameter alpha [1/s]
  double gamma = 4.0;         //!< shape parameter gamma [-], > 1
  double chi = 0.2;           //!< (accel + decel travel) / total travel [-], in (0, 1)
  double cutoff_m = 1.0;      //!< sigma [m], > 0
};

class MhtProfile {
 public:
  //! Throws ControlError for alpha <= 0, gamma <= 1, chi outside (0, 1), a cut-off that is not
  //! shorter than the deceleration phase, or a zero or non-finite travel.
  MhtProfile(double total_travel_m, const MhtParameters& parameters);

  double position_m(double t_s) const;             //!< x(t) [m], signed like the travel
  double speed_m_per_s(double t_s) const;          //!< x'(t) [m/s]
  double acceleration_m_per_s2(double t_s) const;  //!< x''(t) [m/s^2]

  double total_travel_m() const { return sign_ * total_m_; }
  double time_of_max_speed_s() const { return t_a_s_; }  //!< t_A [s]
  double end_of_cruise_s() const { return t_b_s_; }      //!< t_B [s]
  double cutoff_time_s() const { return t_sigma_s_; }    //!< t_sigma [s]
  double max_speed_m_per_s() const { return v_max_; }    //!< [m/s], > 0

 private:
  double tanh_part(double t_s) const;  //!< D' tanh^g(a t)
  double tanh_speed(double t_s) const;
  double tanh_acceleration(double t_s) const;
  double total_m_;
  double sign_;
  MhtParameters p_;
  double accel_decel_m_, cruise_m_;  //!< D', D''
  double t_a_s_, t_b_s_, t_sigma_s_, v_max_;
};

}  // namespace tecs::controllers
