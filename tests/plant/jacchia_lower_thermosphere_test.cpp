// Roberts' closed-form integration below 125 km against the profile and plain quadrature.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tecs/plant/jacchia_lower_thermosphere.hpp"

namespace tecs::plant::jacchia {
namespace {

constexpr double kRa = 6356.766;  // Jacchia's Earth radius [km]

// Jacchia's profile meets its boundary conditions: 183 K at 90 km, Tx at 125 km, rising between.
TEST(JacchiaLowerThermosphere, TemperatureProfileEndsAtT1AndTx) {
  for (double tx : {300.0, 380.0, 450.0}) {
    EXPECT_NEAR(temperature_below_125_km_K(90.0, tx), 183.0, 1e-9);
    EXPECT_NEAR(temperature_below_125_km_K(125.0, tx), tx, 1e-9);
    for (double z = 90.5; z <= 125.0; z += 0.5) {
      EXPECT_GT(temperature_below_125_km_K(z, tx), temperature_below_125_km_K(z - 0.5, tx));
    }
  }
}

// The quartic's roots: T vanishes there (to its rounding, ~1e-9 of the terms), two are real and
// two a complex pair (Roberts' case), and none lies between 90 and 125 km.
TEST(JacchiaLowerThermosphere, RootsOfTheTemperatureQuartic) {
  for (double tx : {300.0, 380.0, 450.0}) {
    const auto roots = temperature_roots_km(tx);
    int real = 0;
    for (const auto& r : roots) {
      const double scale = 0.8 * std::pow(std::abs(r), 4) + 1e6;
      std::complex<double> c = -0.8;
      for (double k : {340.5, -52687.5, 3542400.0}) c = c * r + k;
      c = c * r + (-89284375.0 + std::pow(35.0, 4) * tx / (tx - 183.0));
      EXPECT_LT(std::abs(c) / scale, 1e-9) << "Tx " << tx;
      if (std::abs(r.imag()) < 1e-9) {
        ++real;
        EXPECT_TRUE(r.real() < 90.0 || r.real() > 125.0) << r.real();
      }
    }
    EXPECT_EQ(real, 2) << "Tx " << tx;
  }
}

//! Composite Simpson of N(z) / ((Ra + z)^2 Q(z)) with Q = T(z) 35^4 / ((Tx - T1) c4).
template <std::size_t K>
double simpson(const std::array<double, K>& n, double tx, double za, double z) {
  const auto f = [&](double s) {
    double num = 0.0;
    for (std::size_t i = K; i-- > 0;) num = num * s + n[i];
    const double q = temperature_below_125_km_K(s, tx) * std::pow(35.0, 4) / ((tx - 183.0) * -0.8);
    return num / ((kRa + s) * (kRa + s) * q);
  };
  const int m = 2000;
  const double h = (z - za) / m;
  double sum = f(za) + f(z);
  for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(za + i * h);
  return sum * h / 3.0;
}

// The closed form equals the integral itself: Simpson with 2000 intervals on this smooth
// integrand is exact to ~1e-12 relative. For N = 1 the partial fractions keep 1e-9. For the
// mixed region's N = M(z) they cancel heavily -- A (z - za) alone is ~2e6 times the integral,
// and M at the roots (far outside 90-100 km) is ~1e5 -- so double rounding leaves ~1e-7
// relative; tolerance 1e-6. The integral enters the density as an exponent of order 1, so
// that is a density error of 1e-6, far below the model's own.
TEST(JacchiaLowerThermosphere, HydrostaticIntegralEqualsQuadrature) {
  const std::array<double, 1> one = {1.0};
  const std::array<double, 7> molecular_mass = {-435093.363387, 28275.5646391, -765.33466108,  11.043387545,
                                                -0.08958790995, 0.00038737586, -0.000000697444};
  for (double tx : {300.0, 380.0, 450.0}) {
    const auto roots = temperature_roots_km(tx);
    for (double z : {92.0, 97.0, 100.0}) {
      const double exact = simpson(molecular_mass, tx, 90.0, z);
      EXPECT_NEAR(hydrostatic_integral(molecular_mass, roots, 90.0, z) / exact, 1.0, 1e-6) << tx << " K, " << z << " km";
    }
    for (double z : {101.0, 110.0, 125.0}) {
      const double exact = simpson(one, tx, 100.0, z);
      EXPECT_NEAR(hydrostatic_integral(one, roots, 100.0, z) / exact, 1.0, 1e-9) << tx << " K, " << z << " km";
    }
  }
}

// At the lower boundary the mixed region gives Jacchia's 3.46e-9 g/cm^3, to the 1.7e-8 by
// which the M(z) fit misses M1 = 28.82678 at 90 km.
TEST(JacchiaLowerThermosphere, MixedRegionStartsAtRho1) { EXPECT_NEAR(mixed_region_density_g_cm3(90.0, 380.0) / 3.46e-9, 1.0, 1e-7); }

}  // namespace
}  // namespace tecs::plant::jacchia
