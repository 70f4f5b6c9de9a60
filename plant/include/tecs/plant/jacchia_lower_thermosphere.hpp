#pragma once
// The Jacchia-Roberts atmosphere between 90 and 125 km (Roberts 1971, sections 3-4): the
// barometric equation of the mixed region (90-100 km, mean molecular mass M(z)) and the
// diffusion equation of each constituent (100-125 km), integrated in closed form over
// Jacchia's temperature profile
//
//   T(z) = Tx + (Tx - T1) C(z) / 35^4 = (Tx - T1) c4 Q(z) / 35^4,   Q monic of degree 4.
//
// With gravity g(z) = g0 (Ra / (Ra + z))^2 (heights z in km):
//   mixed:      ln(rho T / M)         falls by K I_M(90, z)
//   diffusion:  ln(n_i T^(1+alpha_i)) falls by M_i K I_1(100, z)
//   K = g0 Ra^2 35^4 / (R* (Tx - T1) c4),   I_N(za, z) = integral of N(s) ds / ((Ra + s)^2 Q(s)).
//
// The integrand is rational. Its partial fractions over the double pole -Ra and the four
// roots r_k of Q (two real and a complex pair; none between 90 and 125 km, where T > 0) give
//   I_N = A (z - za) + a1 ln((Ra + z)/(Ra + za)) + a2 (z - za) / ((Ra + z)(Ra + za))
//         + Re sum_k c_k ln((z - r_k)/(za - r_k)),
//   A  = the z^6 coefficient of N (zero when N has a lower degree),
//   a2 = N(-Ra)/Q(-Ra),  a1 = (N/Q)'(-Ra),  c_k = N(r_k) / ((Ra + r_k)^2 Q'(r_k)).
// Roberts' coefficients p_1..p_6 (q_1..q_6) are these residues with the complex pair folded
// into a real logarithm and an arctangent; the principal complex logarithm is the same sum,
// since the path from za to z is real and never crosses a root.

#include <array>
#include <complex>
#include <span>

namespace tecs::plant::jacchia {

//! T(z) [K] for 90 <= z <= 125 km and the inflection temperature Tx [K].
double temperature_below_125_km_K(double height_km, double inflection_temperature_K);

//! The four roots [km] of Q(z) (T(z) = 0) for inflection temperature Tx [K].
std::array<std::complex<double>, 4> temperature_roots_km(double inflection_temperature_K);

//! I_N(za, z) above, N given by ascending coefficients (at most 7: degree <= 6) [km^-4 x N].
double hydrostatic_integral(std::span<const double> numerator, const std::array<std::complex<double>, 4>& roots_km, double from_km,
                            double to_km);

//! Density [g/cm^3] of the mixed region, 90 <= z <= 100 km, before Jacchia's corrections.
double mixed_region_density_g_cm3(double height_km, double inflection_temperature_K);

//! Density [g/cm^3] of the diffusion region, 100 <= z <= 125 km, before Jacchia's
//! corrections: each constituent from its share of Roberts' fit of rho(100 km)(T_inf).
double diffusion_region_density_g_cm3(double height_km, double inflection_temperature_K, double exospheric_temperature_K);

}  // namespace tecs::plant::jacchia
