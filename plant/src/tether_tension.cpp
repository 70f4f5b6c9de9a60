#include "tecs/plant/tether_tension.hpp"

namespace tecs::plant {

double tether_tension(double length_m, double length_rate_m_per_s, double natural_length_m, double natural_rate_m_per_s,
                      double axial_stiffness_N, double kelvin_voigt_time_s) {
  if (length_m <= natural_length_m) return 0.0;  // slack: no load, never compression
  const double strain = (length_m - natural_length_m) / natural_length_m;
  double tension_N = axial_stiffness_N * strain;
  if (kelvin_voigt_time_s > 0.0) {
    // d eps/dt = (Ldot l_n - L l_n_dot) / l_n^2
    const double strain_rate =
        (length_rate_m_per_s * natural_length_m - length_m * natural_rate_m_per_s) / (natural_length_m * natural_length_m);
    tension_N += axial_stiffness_N * kelvin_voigt_time_s * strain_rate;
    if (tension_N < 0.0) tension_N = 0.0;  // a damper in a string can only unload it, not push
  }
  return tension_N;
}

}  // namespace tecs::plant
