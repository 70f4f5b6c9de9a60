// Eq. (1) against analytic results: Kepler period, libration and longitudinal frequencies,
// equilibrium tension, J2 nodal regression, the Jacobi integral.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "tecs/core/orbit_geometry.hpp"
#include "tecs/plant/gravity.hpp"
#include "tecs/plant/initial_state.hpp"
#include "test_systems.hpp"

namespace tecs {
namespace {

using core::kEarthMu_m3_per_s2;
using core::kPi;
using testing::UpwardZeroCrossings;

constexpr double kRadius450_m = core::kEarthEquatorialRadius_m + 450e3;

// A single mass on a circular orbit at 450 km returns to its starting argument of latitude
// after the Keplerian period 2 pi sqrt(a^3/mu) = 5615.2 s (the paper quotes 5615 s).
// Tolerance 1e-6 relative: RK4 at 1 s has a phase error ~ (n h)^4 n t / 120 ~ 1e-17, so what
// is left is the crossing interpolation (1 s samples, error << 1 ms).
TEST(ChainDynamics, KeplerPeriodOfASingleMassAt450km) {
  core::Scenario sc = testing::base_scenario(6000.0, 1.0, 1.0);
  sc.bodies = {testing::body("station", 306e3)};
  plant::Plant p(sc);
  const double expected_s = 2.0 * kPi * std::sqrt(std::pow(kRadius450_m, 3) / kEarthMu_m3_per_s2);
  double previous_u = 0.0, previous_t = 0.0, period_s = 0.0;
  testing::run_plant(p, [&](const plant::Plant& pl) {
    const double u = core::argument_of_latitude(pl.model().position(pl.state(), 0), pl.model().velocity(pl.state(), 0));
    const double t = pl.time_s();
    if (period_s == 0.0 && previous_u > 1.5 * kPi && u < 0.5 * kPi) {
      period_s = previous_t + (t - previous_t) * (2.0 * kPi - previous_u) / (2.0 * kPi - previous_u + u);
    }
    previous_u = u;
    previous_t = t;
  });
  RecordProperty("period_s", std::to_string(period_s));
  EXPECT_NEAR(period_s / expected_s, 1.0, 1e-6);
  EXPECT_NEAR(period_s, 5615.0, 1.0);
}

// Small librations of a stiff dumbbell on a circular orbit: in-plane at sqrt(3) Omega,
// out-of-plane at 2 Omega (linearised pendulum in the gravity-gradient field). Tolerance 1e-3:
// the amplitude correction for 1 deg is -A^2/4 = -8e-5 (in plane), the elastic coupling
// shifts the in-plane mode by ~7 Omega^2/(2 k/mu) = 7e-5 for 2 km of Kevlar between 1 t masses,
// and finite-length terms are O((L/R)^2).
struct LibrationCase {
  double theta_deg, phi_deg, expected_over_omega;
  bool in_plane;
};
class Libration : public ::testing::TestWithParam<LibrationCase> {};

TEST_P(Libration, StiffDumbbellFrequencyMatchesLinearTheory) {
  const LibrationCase c = GetParam();
  core::Scenario sc = testing::dumbbell(1000.0, 1000.0, 2000.0, 5.0 * 5615.0, 2.0, 0.5);
  sc.initial.libration_in_plane_rad = c.theta_deg * core::kDegToRad;
  sc.initial.libration_out_of_plane_rad = c.phi_deg * core::kDegToRad;
  plant::Plant p(sc);
  const double omega = p.initial_equilibrium().rate_rad_per_s;
  UpwardZeroCrossings crossings;
  testing::run_plant(p, [&](const plant::Plant& pl) {
    const auto g = pl.measure().geometry;
    crossings.add(pl.time_s(), c.in_plane ? g.libration_in_plane_rad : g.libration_out_of_plane_rad);
  });
  ASSERT_GE(crossings.times().size(), 5u);
  RecordProperty("frequency_ratio", std::to_string(crossings.angular_frequency() / (c.expected_over_omega * omega)));
  EXPECT_NEAR(crossings.angular_frequency() / (c.expected_over_omega * omega), 1.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(InAndOutOfPlane, Libration,
                         ::testing::Values(LibrationCase{1.0, 0.0, std::sqrt(3.0), true}, LibrationCase{0.0, 1.0, 2.0, false}));

// Elastic dumbbell along the local vertical, masses m_a = m_b, reduced mass mu_r, k = EA/l0.
// Linearised in the orbiting frame (polar coordinates L, theta; Omega the orbit rate):
//   L'' - L (Omega + theta')^2 = Omega^2 L (3 cos^2 theta - 1) - T/mu_r
//   L theta'' + 2 L' (Omega + theta') = -3 Omega^2 L sin theta cos theta
// Equilibrium: T_e = 3 Omega^2 mu_r L_e, L_e = k l0 / (k - 3 Omega^2 mu_r).
// Small motion about it, a = k/mu_r - 3 Omega^2:  (s^2 + a)(s^2 + 3 Omega^2) + 4 Omega^2 s^2 = 0,
// so the longitudinal mode is  w^2 = [(a + 7 Omega^2) + sqrt((a + 7 Omega^2)^2 - 12 a Omega^2)] / 2,
// neither sqrt(k/mu_r) nor sqrt(a): the Coriolis force couples stretch and libration.
// A soft tether (k/mu_r = 30 Omega^2) makes the three candidates differ by 2-8 %.
TEST(ChainDynamics, ElasticDumbbellLongitudinalFrequencyAndEquilibriumTension) {
  const double n = core::kepler_mean_motion(kRadius450_m);
  const double mass_kg = 1000.0, reduced_kg = mass_kg / 2.0, natural_m = 1000.0;
  const double k_N_per_m = 30.0 * n * n * reduced_kg;
  core::Scenario sc = testing::dumbbell(mass_kg, mass_kg, natural_m, 12000.0, 1.0, 1.0);
  auto& mat = sc.segments[0].material;
  mat.youngs_modulus_Pa = k_N_per_m * natural_m / (kPi * mat.diameter_m * mat.diameter_m / 4.0);
  plant::Plant p(sc);

  // Equilibrium against the linear theory; O(L/R) = 2e-4 separates the two, tolerance 1e-3.
  const double l_e = k_N_per_m * natural_m / (k_N_per_m - 3.0 * n * n * reduced_kg);
  const double t_e = 3.0 * n * n * reduced_kg * l_e;
  const auto& eq = p.initial_equilibrium();
  EXPECT_NEAR(eq.stretched_length_m[0] / l_e, 1.0, 1e-3);
  EXPECT_NEAR(eq.tension_N[0] / t_e, 1.0, 1e-3);
  // And it is a rest state of the dynamics: the tension holds over 500 s to 1e-6.
  {
    core::Scenario still = sc;
    still.simulation.duration_s = 500.0;
    plant::Plant q(still);
    double worst = 0.0;
    testing::run_plant(
        q, [&](const plant::Plant& pl) { worst = std::max(worst, std::abs(pl.measure().segments[0].tension_N / eq.tension_N[0] - 1.0)); });
    EXPECT_LT(worst, 1e-6);
  }

  // Start in the pure longitudinal mode: dL(0) = A, theta'(0) = B w with
  // B = 2 Omega A w / (L_e (3 Omega^2 - w^2)) (from the tangential equation).
  const double a = k_N_per_m / reduced_kg - 3.0 * n * n;
  const double sum = a + 7.0 * n * n;
  const double w = std::sqrt((sum + std::sqrt(sum * sum - 12.0 * a * n * n)) / 2.0);
  const double amplitude_m = 1.0;
  const double theta_rate = 2.0 * n * amplitude_m * w / (eq.stretched_length_m[0] * (3.0 * n * n - w * w)) * w;
  Eigen::VectorXd x = p.state();
  const Eigen::Vector3d r0 = p.model().position(x, 0), r1 = p.model().position(x, 1);
  const Eigen::Vector3d up = (r1 - r0).normalized();
  const Eigen::Vector3d cm = (r0 + r1) / 2.0;
  const Eigen::Matrix3d orf = core::eci_from_orbital_frame(cm, (p.model().velocity(x, 0) + p.model().velocity(x, 1)) / 2.0);
  const Eigen::Vector3d along = orf.col(0);
  x.segment<3>(0) -= 0.5 * amplitude_m * up;
  x.segment<3>(3) += 0.5 * amplitude_m * up;
  x.segment<3>(6) -= 0.5 * eq.stretched_length_m[0] * theta_rate * along;
  x.segment<3>(9) += 0.5 * eq.stretched_length_m[0] * theta_rate * along;
  p.set_state(x);

  UpwardZeroCrossings crossings;
  const double l_mean = eq.stretched_length_m[0];
  testing::run_plant(p, [&](const plant::Plant& pl) { crossings.add(pl.time_s(), pl.measure().segments[0].length_m - l_mean); });
  ASSERT_GE(crossings.times().size(), 8u);
  const double measured = crossings.angular_frequency();
  RecordProperty("measured_over_theory", std::to_string(measured / w));
  RecordProperty("tension_over_theory", std::to_string(eq.tension_N[0] / t_e));
  // Tolerance 3e-3: amplitude 1 m on 1111 m is linear to 1e-3; the alternatives are 2.3 % away.
  EXPECT_NEAR(measured / w, 1.0, 3e-3);
  EXPECT_GT(std::abs(measured / std::sqrt(k_N_per_m / reduced_kg) - 1.0), 0.015);
}

// J2 turns the orbit plane: mean nodal rate dRAAN/dt = -(3/2) n J2 (Re/p)^2 cos i
// (= -6.9 deg/day at 450 km, 28.5 deg). Fitted over ten orbits from osculating elements.
// Tolerance 1 %: the initial state is osculating-circular, so the mean elements differ from it
// by O(J2) = 1e-3 relative, and second-order J2 terms are of the same order.
TEST(ChainDynamics, J2NodalRegressionRate) {
  core::Scenario sc = testing::base_scenario(10.0 * 5615.0, 1.0, 1.0);
  sc.environment.j2 = true;
  sc.bodies = {testing::body("station", 306e3)};
  plant::Plant p(sc);
  double st = 0, sy = 0, stt = 0, sty = 0;
  double count = 0;
  testing::run_plant(p, [&](const plant::Plant& pl) {
    if (pl.tick() % 10 != 0) return;
    const double t = pl.time_s();
    const double raan = core::right_ascension_of_node(pl.model().position(pl.state(), 0), pl.model().velocity(pl.state(), 0));
    const double y = raan > kPi ? raan - 2.0 * kPi : raan;
    st += t;
    sy += y;
    stt += t * t;
    sty += t * y;
    count += 1;
  });
  const double slope = (count * sty - st * sy) / (count * stt - st * st);
  const double n = core::kepler_mean_motion(kRadius450_m);
  const double ratio = core::kEarthEquatorialRadius_m / kRadius450_m;
  const double expected = -1.5 * n * core::kEarthJ2 * ratio * ratio * std::cos(sc.orbit.inclination_rad);
  RecordProperty("nodal_rate_over_theory", std::to_string(slope / expected));
  EXPECT_NEAR(slope / expected, 1.0, 0.01);
}

// Jacobi integral: with spherical gravity, no drag and no control, energy E and angular
// momentum H are each constant, so J = E - Omega . H (the Jacobi integral of the frame turning
// at Omega about the orbit normal) is too. E includes the tethers' elastic energy
// EA (L - l_n)^2 / (2 l_n) when taut.
double jacobi_integral(const plant::Plant& p, const Eigen::Vector3d& frame_rate) {
  const auto& m = p.model();
  const auto& x = p.state();
  double energy = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m.body_count(); ++i) {
    const double mass = m.bodies()[i].mass_kg;
    const Eigen::Vector3d r = m.position(x, i), v = m.velocity(x, i);
    energy += 0.5 * mass * v.squaredNorm() + mass * plant::gravity_potential(r, false);
    h += mass * r.cross(v);
  }
  const auto meas = p.measure();
  for (std::size_t j = 0; j < m.segment_count(); ++j) {
    const double stretch = meas.segments[j].length_m - meas.segments[j].natural_length_m;
    if (stretch > 0.0) energy += 0.5 * m.segments()[j].axial_stiffness_N * stretch * stretch / meas.segments[j].natural_length_m;
  }
  return energy - frame_rate.dot(h);
}

// 20 orbits of the paper's chain, librating 5 deg in plane and 2 deg out of plane, RK4 at
// 0.1 s. The libration energy is ~ (3/2) Omega^2 I theta^2 = 3e4 J. The bound on the drift of
// J is 1e-4 of it (3 J): J itself is ~3e13 J, so its double rounding is ~0.01 J per
// evaluation, and rounding of the ECI positions (1e-9 m against 2.6e6 N of gravity on the
// Station) random-walks to ~2.6e-3 J x sqrt(1.1e6 steps) = 3 J at worst; RK4's own energy
// error for the fastest mode (w h = 0.012) is ~(w h)^6/72 per step, ~1e-8 of that mode's energy.
TEST(ChainDynamics, JacobiIntegralConservedOverTwentyOrbits) {
  core::Scenario sc = testing::paper_chain(20.0 * 5615.0, 10.0, 0.1);
  sc.initial.libration_in_plane_rad = 5.0 * core::kDegToRad;
  sc.initial.libration_out_of_plane_rad = 2.0 * core::kDegToRad;
  plant::Plant p(sc);
  const Eigen::Vector3d frame_rate =
      p.initial_equilibrium().rate_rad_per_s * core::orbit_normal(sc.orbit.inclination_rad, sc.orbit.raan_rad);
  const double j0 = jacobi_integral(p, frame_rate);
  double worst_J = 0.0;
  testing::run_plant(p, [&](const plant::Plant& pl) {
    if (pl.tick() % 1000 == 0) worst_J = std::max(worst_J, std::abs(jacobi_integral(pl, frame_rate) - j0));
  });
  RecordProperty("jacobi_drift_J", std::to_string(worst_J));
  EXPECT_LT(worst_J, 3.0);
}

}  // namespace
}  // namespace tecs
