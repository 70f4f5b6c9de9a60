#pragma once
// Constants of the Jacchia-Roberts atmosphere (private to plant/src/jacchia_*.cpp).
//
// Sources: L. G. Jacchia, "New static models of the thermosphere and exosphere with empirical
// temperature profiles", SAO Special Report 313 (1970) and SR 332 (1971); C. E. Roberts, "An
// analytic model for upper atmosphere densities based upon Jacchia's 1970 models", Celestial
// Mechanics 4 (1971) 368-377, whose polynomial fits (temperature below 125 km, mean
// molecular mass 90-100 km, density at 100 km, constituent densities at 125 km, the profile
// parameter l) are reproduced in the GTDS mathematical specification (Long et al. 1989) and in
// Vallado, "Fundamentals of Astrodynamics and Applications", App. B. Heights in km,
// temperatures in K, densities in g/cm^3 (converted to kg/m^3 at the interface).

#include <array>

namespace tecs::plant::jacchia {

inline constexpr double kGasConstant = 8.31432;      //!< R* [J/(mol K)], Jacchia's value
inline constexpr double kAvogadro = 6.022045e23;     //!< [1/mol]
inline constexpr double kEarthRadius_km = 6356.766;  //!< Jacchia's Earth radius R_a [km]
inline constexpr double kG0 = 9.80665;               //!< [m/s^2]; with km and g/mol, M g0 / (R* T) is in 1/km

inline constexpr double kZ1_km = 90.0;                               //!< lower boundary
inline constexpr double kZ2_km = 100.0;                              //!< top of the mixed region
inline constexpr double kZx_km = 125.0;                              //!< inflection point of the temperature profile
inline constexpr double kT1_K = 183.0;                               //!< temperature at 90 km
inline constexpr double kRho1_g_cm3 = 3.46e-9;                       //!< density at 90 km
inline constexpr double kM1_g_mol = 28.82678;                        //!< mean molecular mass at 90 km
inline constexpr double kM0_g_mol = 28.96;                           //!< mean molecular mass at sea level
inline constexpr double kZxMinusZ1Pow4 = 35.0 * 35.0 * 35.0 * 35.0;  //!< (zx - z1)^4 [km^4]

//! C(z), ascending powers of z [km]: T(z) = Tx + (Tx - T1) C(z) / 35^4 below 125 km;
//! C(90) = -35^4, C(125) = 0.
inline constexpr std::array<double, 5> kTemperaturePolynomial = {-89284375.0, 3542400.0, -52687.5, 340.5, -0.8};

//! Mean molecular mass M(z) [g/mol] of the mixed region, 90-100 km, ascending powers of z [km].
inline constexpr std::array<double, 7> kMolecularMassPolynomial = {-435093.363387, 28275.5646391, -765.33466108,  11.043387545,
                                                                   -0.08958790995, 0.00038737586, -0.000000697444};

//! rho(100 km) / M0 [mol/cm^3] as a polynomial of T_inf [K] (Roberts' fit).
inline constexpr std::array<double, 7> kDensity100Polynomial = {0.1985549e-10, -0.1833490e-14, 0.1711735e-17, -0.1021474e-20,
                                                                0.3727894e-24, -0.7734110e-28, 0.7026942e-32};

//! l(T_inf) [km] of the temperature profile above 125 km.
inline constexpr std::array<double, 5> kProfileLPolynomial = {0.1031445e5, 0.2341230e1, 0.1579202e-2, -0.1252487e-5, 0.2462708e-9};

//! Temperature at the inflection point: Tx = a + b T_inf + c exp(d T_inf) (Jacchia 1971).
inline constexpr double kTxA = 371.6678, kTxB = 0.0518806, kTxC = -294.3505, kTxD = -0.00216222;

//! The diffusing constituents, in this order.
enum Constituent { kN2 = 0, kO2, kO, kAr, kHe, kConstituents };

inline constexpr std::array<double, kConstituents> kMolecularMass_g_mol = {28.0134, 31.9988, 15.9994, 39.948, 4.0026};
inline constexpr double kHydrogenMass_g_mol = 1.00797;
//! Thermal diffusion coefficients alpha_i (only helium's is not zero).
inline constexpr std::array<double, kConstituents> kThermalDiffusion = {0.0, 0.0, 0.0, 0.0, -0.38};
//! Mole fractions at 100 km (sum of fraction x mass = M0).
inline constexpr std::array<double, kConstituents> kFraction100 = {0.78110, 0.161778, 0.095544, 0.0093432, 0.61471e-5};

//! log10 of the number density at 125 km [1/cm^3] of each constituent, polynomials of T_inf [K].
inline constexpr std::array<std::array<double, 7>, kConstituents> kLogDensity125Polynomial = {{
    {0.1093155e2, 0.1186783e-2, -0.1677341e-5, 0.1420228e-8, -0.7139785e-12, 0.1969715e-15, -0.2296182e-19},  // N2
    {0.9924237e1, 0.1600311e-2, -0.2274761e-5, 0.1938454e-8, -0.9782183e-12, 0.2698450e-15, -0.3131808e-19},  // O2
    {0.1097083e2, 0.6118742e-4, -0.1165003e-6, 0.9239354e-10, -0.3490739e-13, 0.5116298e-17, 0.0},            // O
    {0.8049405e1, 0.2382822e-2, -0.3391366e-5, 0.2909714e-8, -0.1481702e-11, 0.4127600e-15, -0.4837461e-19},  // Ar
    {0.7646886e1, -0.4383486e-3, 0.4694319e-6, -0.2894886e-9, 0.9451989e-13, -0.1270838e-16, 0.0},            // He
}};

//! Polynomial with ascending coefficients, by Horner's rule.
template <std::size_t N>
constexpr double polynomial(const std::array<double, N>& c, double x) {
  double s = c[N - 1];
  for (std::size_t i = N - 1; i-- > 0;) s = s * x + c[i];
  return s;
}

}  // namespace tecs::plant::jacchia
