#include "tecs/plant/jacchia_lower_thermosphere.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "jacchia_constants.hpp"

namespace tecs::plant::jacchia {

namespace {
using Complex = std::complex<double>;
constexpr double kRa = kEarthRadius_km;
constexpr double kC4 = kTemperaturePolynomial[4];

//! Monic Q(z) = P(z)/c4, P = C(z) + 35^4 Tx/(Tx - T1): ascending coefficients.
std::array<double, 5> monic_quartic(double tx) {
  std::array<double, 5> q{};
  for (std::size_t i = 0; i < 5; ++i) q[i] = kTemperaturePolynomial[i] / kC4;
  q[0] += kZxMinusZ1Pow4 * tx / (tx - kT1_K) / kC4;
  return q;
}

template <class T>
T evaluate(std::span<const double> c, T x) {
  T s = c.empty() ? T(0) : T(c.back());
  for (std::size_t i = c.size() - 1; i-- > 0;) s = s * x + c[i];
  return s;
}

template <class T>
T derivative(std::span<const double> c, T x) {
  T s(0);
  for (std::size_t i = c.size() - 1; i >= 1; --i) s = s * x + static_cast<double>(i) * c[i];
  return s;
}
}  // namespace

double temperature_below_125_km_K(double z, double tx) {
  return tx + (tx - kT1_K) * polynomial(kTemperaturePolynomial, z) / kZxMinusZ1Pow4;
}

std::array<Complex, 4> temperature_roots_km(double tx) {
  const std::array<double, 5> q = monic_quartic(tx);
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) companion(i, 3) = -q[static_cast<std::size_t>(i)];
  for (int i = 1; i < 4; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(companion, false);
  if (solver.info() != Eigen::Success) throw std::runtime_error("Jacchia-Roberts: roots of T(z) not found");
  std::array<Complex, 4> roots;
  for (int i = 0; i < 4; ++i) {
    Complex r = solver.eigenvalues()[i];
    for (int k = 0; k < 2; ++k) r -= evaluate<Complex>(q, r) / derivative<Complex>(q, r);  // polish
    roots[static_cast<std::size_t>(i)] = r;
  }
  return roots;
}

double hydrostatic_integral(std::span<const double> n, const std::array<Complex, 4>& roots, double za, double z) {
  if (n.size() > 7) throw std::invalid_argument("hydrostatic_integral: numerator of degree > 6");
  // Q and Q' at any point, from the roots (Q monic).
  const auto q_of = [&](Complex s) { return (s - roots[0]) * (s - roots[1]) * (s - roots[2]) * (s - roots[3]); };
  const auto dq_of = [&](Complex s) {
    Complex sum(0.0);
    for (std::size_t k = 0; k < 4; ++k) {
      Complex product(1.0);
      for (std::size_t m = 0; m < 4; ++m) product *= (m == k) ? Complex(1.0) : (s - roots[m]);
      sum += product;
    }
    return sum;
  };
  const double lead = n.size() == 7 ? n[6] : 0.0;
  const double q_ra = q_of(-kRa).real(), dq_ra = dq_of(-kRa).real();
  const double n_ra = evaluate<double>(n, -kRa), dn_ra = derivative<double>(n, -kRa);
  const double a2 = n_ra / q_ra;
  const double a1 = (dn_ra * q_ra - n_ra * dq_ra) / (q_ra * q_ra);
  double integral = lead * (z - za) + a1 * std::log((kRa + z) / (kRa + za)) + a2 * (z - za) / ((kRa + z) * (kRa + za));
  Complex roots_part(0.0);
  for (const Complex& r : roots) {
    const Complex residue = evaluate<Complex>(n, r) / ((kRa + r) * (kRa + r) * dq_of(r));
    roots_part += residue * std::log((z - r) / (za - r));
  }
  return integral + roots_part.real();
}

double mixed_region_density_g_cm3(double z, double tx) {
  const double k = kG0 * kRa * kRa * kZxMinusZ1Pow4 / (kGasConstant * (tx - kT1_K) * kC4);
  const double integral = hydrostatic_integral(kMolecularMassPolynomial, temperature_roots_km(tx), kZ1_km, z);
  const double molecular_mass = polynomial(kMolecularMassPolynomial, z);
  return kRho1_g_cm3 * (molecular_mass / kM1_g_mol) * (kT1_K / temperature_below_125_km_K(z, tx)) * std::exp(-k * integral);
}

double diffusion_region_density_g_cm3(double z, double tx, double tinf) {
  static constexpr std::array<double, 1> kOne = {1.0};
  const double k = kG0 * kRa * kRa * kZxMinusZ1Pow4 / (kGasConstant * (tx - kT1_K) * kC4);
  const double integral = hydrostatic_integral(kOne, temperature_roots_km(tx), kZ2_km, z);
  const double moles_100 = polynomial(kDensity100Polynomial, tinf);  // rho(100)/M0 [mol/cm^3]
  const double t100_over_t = temperature_below_125_km_K(kZ2_km, tx) / temperature_below_125_km_K(z, tx);
  double density = 0.0;
  for (std::size_t i = 0; i < kConstituents; ++i) {
    const double m = kMolecularMass_g_mol[i];
    density += moles_100 * kFraction100[i] * m * std::pow(t100_over_t, 1.0 + kThermalDiffusion[i]) * std::exp(-m * k * integral);
  }
  return density;
}

}  // namespace tecs::plant::jacchia
