#include "tecs/controllers/mht_profile.hpp"

#include <cmath>
#include <string>

#include "tecs/controllers/control_error.hpp"

namespace tecs::controllers {

MhtProfile::MhtProfile(double total_travel_m, const MhtParameters& p) : p_(p) {
  if (!std::isfinite(total_travel_m) || total_travel_m == 0.0) {
    throw ControlError("MHT law: the travel must be finite and non-zero, got " + std::to_string(total_travel_m) + " m");
  }
  if (!(p.alpha_per_s > 0.0) || !std::isfinite(p.alpha_per_s)) {
    throw ControlError("MHT law: alpha must be > 0 1/s, got " + std::to_string(p.alpha_per_s));
  }
  if (!(p.gamma > 1.0) || !std::isfinite(p.gamma)) {
    throw ControlError("MHT law: gamma must be > 1 (the speed must start at zero), got " + std::to_string(p.gamma));
  }
  if (!(p.chi > 0.0 && p.chi < 1.0)) throw ControlError("MHT law: chi must be in (0, 1), got " + std::to_string(p.chi));
  sign_ = total_travel_m > 0.0 ? 1.0 : -1.0;
  total_m_ = std::abs(total_travel_m);
  accel_decel_m_ = p.chi * total_m_;     // Eq. (4b)
  cruise_m_ = (1.0 - p.chi) * total_m_;  // Eq. (4c)
  const double g = p.gamma;
  const double u_a = std::sqrt((g - 1.0) / (g + 1.0));
  t_a_s_ = std::atanh(u_a) / p.alpha_per_s;
  v_max_ = accel_decel_m_ * g * p.alpha_per_s * std::pow(u_a, g - 1.0) * (1.0 - u_a * u_a);
  t_b_s_ = t_a_s_ + cruise_m_ / v_max_;
  const double decel_m = accel_decel_m_ * (1.0 - std::pow(u_a, g));
  if (!(p.cutoff_m > 0.0) || !(p.cutoff_m < decel_m)) {
    throw ControlError("MHT law: the cut-off sigma must be > 0 m and shorter than the deceleration phase (" + std::to_string(decel_m) +
                       " m), got " + std::to_string(p.cutoff_m) + " m");
  }
  const double u_sigma = std::pow(1.0 - p.cutoff_m / accel_decel_m_, 1.0 / g);
  t_sigma_s_ = std::atanh(u_sigma) / p.alpha_per_s + (t_b_s_ - t_a_s_);
}

double MhtProfile::tanh_part(double t) const { return accel_decel_m_ * std::pow(std::tanh(p_.alpha_per_s * t), p_.gamma); }

double MhtProfile::tanh_speed(double t) const {
  const double u = std::tanh(p_.alpha_per_s * t);
  return accel_decel_m_ * p_.gamma * p_.alpha_per_s * std::pow(u, p_.gamma - 1.0) * (1.0 - u * u);
}

double MhtProfile::tanh_acceleration(double t) const {
  const double u = std::tanh(p_.alpha_per_s * t);
  const double g = p_.gamma, a = p_.alpha_per_s;
  if (u == 0.0) return g == 2.0 ? accel_decel_m_ * 2.0 * a * a : 0.0;
  return accel_decel_m_ * g * a * a * std::pow(u, g - 2.0) * (1.0 - u * u) * ((g - 1.0) * (1.0 - u * u) - 2.0 * u * u);
}

double MhtProfile::position_m(double t) const {
  if (t <= 0.0) return 0.0;
  double x;
  if (t < t_a_s_)
    x = tanh_part(t);  // Eq. (3a)
  else if (t < t_b_s_)
    x = tanh_part(t_a_s_) + cruise_m_ * (t - t_a_s_) / (t_b_s_ - t_a_s_);  // Eq. (3b)
  else
    x = tanh_part(std::min(t, t_sigma_s_) - (t_b_s_ - t_a_s_)) + cruise_m_;  // Eq. (3c), held after t_sigma
  return sign_ * x;
}

double MhtProfile::speed_m_per_s(double t) const {
  if (t <= 0.0 || t > t_sigma_s_) return 0.0;
  if (t < t_a_s_) return sign_ * tanh_speed(t);
  if (t < t_b_s_) return sign_ * v_max_;
  return sign_ * tanh_speed(t - (t_b_s_ - t_a_s_));
}

double MhtProfile::acceleration_m_per_s2(double t) const {
  if (t <= 0.0 || t > t_sigma_s_) return 0.0;
  if (t < t_a_s_) return sign_ * tanh_acceleration(t);
  if (t < t_b_s_) return 0.0;
  return sign_ * tanh_acceleration(t - (t_b_s_ - t_a_s_));
}

}  // namespace tecs::controllers
