#include "tecs/plant/wire_view_factor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "tecs/core/constants.hpp"

namespace tecs::plant {

namespace {
using core::kPi;

//! integral of sin^2 from 0 to x.
double sin2_integral(double x) { return 0.5 * (x - std::sin(x) * std::cos(x)); }

// Table: rho in [kRhoMin, pi/2] (heights from ~0 to 20 Re), psi in [0, pi/2] by 1 deg. f is
// even in psi and has a kink in curvature where the axis enters the cap (psi = rho), so the
// grid is uniform in the angle itself. The table holds f / (1 - cos rho), f over the cap's
// solid angle (up to 2 pi): smooth and of order one even where f itself goes as rho^2.
constexpr double kRhoMin = 0.05;
constexpr int kRhoNodes = 97;
constexpr int kPsiNodes = 91;

struct Table {
  std::array<std::array<double, kPsiNodes>, kRhoNodes> f{};
  Table() {
    for (int i = 0; i < kRhoNodes; ++i) {
      const double rho = kRhoMin + (0.5 * kPi - kRhoMin) * i / (kRhoNodes - 1);
      for (int k = 0; k < kPsiNodes; ++k) {
        const double psi = 0.5 * kPi * k / (kPsiNodes - 1);
        f[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = wire_view_factor_by_quadrature(rho, psi) / (1.0 - std::cos(rho));
      }
    }
  }
};

const Table& table() {
  static const Table t;
  return t;
}
}  // namespace

double wire_view_factor_by_quadrature(double rho, double psi) {
  psi = std::min(std::abs(psi), kPi - std::abs(psi));  // f is even about the axis: psi in [0, pi/2]
  double sum = 0.0;
  // chi where the whole circle of azimuths is inside the cap: [0, rho - psi] (axis inside it).
  if (psi < rho) sum += kPi * sin2_integral(rho - psi);
  // The partly covered range |rho - psi| < chi < min(rho + psi, pi): beta0 from the cosine rule.
  const double lo = std::abs(rho - psi), hi = std::min(rho + psi, kPi);
  if (hi > lo) {
    // chi = lo + (hi - lo)(1 - cos s)/2 clusters the nodes at both ends, where beta0 has a
    // square-root edge; composite Simpson in s, which converges as 1/N^4 on the smooth result
    // (48 intervals: < 1e-7 relative).
    constexpr int kIntervals = 48;
    const double ds = kPi / kIntervals;
    double partial = 0.0;
    for (int j = 0; j <= kIntervals; ++j) {
      const double s = j * ds;
      const double chi = lo + 0.5 * (hi - lo) * (1.0 - std::cos(s));
      const double jacobian = 0.5 * (hi - lo) * std::sin(s);
      const double den = std::sin(chi) * std::sin(psi);
      const double cos_beta0 = den > 0.0 ? std::clamp((std::cos(rho) - std::cos(chi) * std::cos(psi)) / den, -1.0, 1.0) : 1.0;
      const double weight = (j == 0 || j == kIntervals) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      partial += weight * std::acos(cos_beta0) * std::sin(chi) * std::sin(chi) * jacobian;
    }
    sum += partial * ds / 3.0;
  }
  return 2.0 / (kPi * kPi) * sum;
}

double wire_view_factor(double rho, double cos_axis_to_nadir) {
  const Table& t = table();
  const double x = std::clamp((rho - kRhoMin) / (0.5 * kPi - kRhoMin) * (kRhoNodes - 1), 0.0, kRhoNodes - 1.0);
  const double y = std::acos(std::clamp(std::abs(cos_axis_to_nadir), 0.0, 1.0)) / (0.5 * kPi) * (kPsiNodes - 1);
  const int i = std::min(static_cast<int>(x), kRhoNodes - 2);
  const int k = std::min(static_cast<int>(y), kPsiNodes - 2);
  const double fx = x - i, fy = y - k;
  const auto& r0 = t.f[static_cast<std::size_t>(i)];
  const auto& r1 = t.f[static_cast<std::size_t>(i) + 1];
  const auto ku = static_cast<std::size_t>(k);
  const double per_solid_angle = (1.0 - fx) * ((1.0 - fy) * r0[ku] + fy * r0[ku + 1]) + fx * ((1.0 - fy) * r1[ku] + fy * r1[ku + 1]);
  return per_solid_angle * (1.0 - std::cos(rho));
}

}  // namespace tecs::plant
