#pragma once
// Tension of an elastic, tension-only tether segment (Eq. 1's F_T), with optional
// Kelvin–Voigt internal damping:
//
//   strain eps = (L - l_n) / l_n,   T = EA (eps + tau * d eps/dt)   when taut,
//   T = 0 when slack (L <= l_n) and never negative: a string cannot push.
//
// l_n is the natural length at the segment's current temperature.

namespace tecs::plant {

//! Tension [N] for a segment of length L [m] changing at Ldot [m/s], natural length
//! natural_length [m] changing at natural_rate [m/s], axial stiffness EA [N] and Kelvin–Voigt
//! time tau [s].
double tether_tension(double length_m, double length_rate_m_per_s, double natural_length_m, double natural_rate_m_per_s,
                      double axial_stiffness_N, double kelvin_voigt_time_s);

}  // namespace tecs::plant
