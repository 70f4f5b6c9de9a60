#pragma once
// Identifies the modes of a sampled free response by least-squares autoregression
//   y_k = a_1 y_{k-1} + ... + a_n y_{k-n}:
// the roots z of z^n - a_1 z^(n-1) - ... - a_n map to continuous poles s = ln(z)/dt; a
// complex pair gives w_n = |s| and zeta = -Re(s)/|s|. Exact for a noise-free response of
// order n. A closed loop with a filter in it has more than one mode, so the tests fit order 4
// and take the oscillatory pair nearest the frequency they expect.

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace tecs::testing {

struct ModeFit {
  double natural_frequency_rad_per_s = 0.0;
  double damping_ratio = 0.0;
};

//! Continuous-time poles of an order-n autoregression fitted to y sampled every dt_s.
inline std::vector<std::complex<double>> autoregressive_poles(const std::vector<double>& y, double dt_s, int order) {
  const int n = order;
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (std::size_t k = static_cast<std::size_t>(n); k < y.size(); ++k) {
    Eigen::VectorXd row(n);
    for (int i = 0; i < n; ++i) row[i] = y[k - 1 - static_cast<std::size_t>(i)];
    normal += row * row.transpose();
    rhs += row * y[k];
  }
  const Eigen::VectorXd a = normal.ldlt().solve(rhs);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  companion.row(0) = a.transpose();
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::VectorXcd z = companion.eigenvalues();
  std::vector<std::complex<double>> s;
  s.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) s.push_back(std::log(z[i]) / dt_s);
  return s;
}

//! The oscillatory mode (complex pole pair) whose natural frequency is nearest expected.
inline ModeFit mode_nearest(const std::vector<double>& y, double dt_s, double expected_rad_per_s, int order = 4) {
  ModeFit best;
  double distance = std::numeric_limits<double>::infinity();
  for (const auto& p : autoregressive_poles(y, dt_s, order)) {
    if (p.imag() <= 1e-9) continue;
    const double w = std::abs(p);
    if (std::abs(std::log(w / expected_rad_per_s)) < distance) {
      distance = std::abs(std::log(w / expected_rad_per_s));
      best.natural_frequency_rad_per_s = w;
      best.damping_ratio = -p.real() / w;
    }
  }
  return best;
}

}  // namespace tecs::testing
