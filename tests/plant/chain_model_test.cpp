// The chain model's state [r, v, T] and the thermal coupling through the CTE (Eq. 2's effect
// on Eq. 1): layout, constant temperatures without a heat balance, and the tension step at a
// terminator crossing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tecs/core/radial_equilibrium.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

// make_state and the accessors agree on [r_0..r_{N-1}, v_0..v_{N-1}, T_0..T_{N-2}].
TEST(ChainModel, StateLayoutIsPositionsVelocitiesTemperatures) {
  const core::Scenario sc = testing::paper_chain(1.0, 10.0, 0.1);
  const auto model = make_chain_model(sc);
  ASSERT_EQ(model->state_size(), 6u * 4u + 3u);
  EXPECT_EQ(model->temperature_offset(), 24u);
  std::vector<Eigen::Vector3d> r, v;
  for (int i = 0; i < 4; ++i) {
    r.emplace_back(1.0 + i, 2.0 + i, 3.0 + i);
    v.emplace_back(-1.0 - i, -2.0 - i, -3.0 - i);
  }
  const std::vector<double> t = {280.0, 290.0, 300.0};
  const Eigen::VectorXd x = model->make_state(r, v, t);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(model->position(x, i), r[i]);
    EXPECT_EQ(model->velocity(x, i), v[i]);
    EXPECT_EQ(x.segment<3>(static_cast<Eigen::Index>(3 * i)), r[i]);
  }
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(model->temperature(x, j), t[j]);
  EXPECT_THROW(model->make_state(r, v, std::vector<double>(2, 290.0)), std::invalid_argument);
}

// The plant starts every segment at initial.tether_temperature_K; with thermal off they stay
// there (dT/dt = 0), and the natural length is l_0 (1 + CTE (T - T_ref)).
TEST(ChainModel, TemperaturesHoldWithoutTheThermalModel) {
  core::Scenario sc = testing::paper_chain(20.0, 10.0, 0.1);
  sc.initial.tether_temperature_K = 300.0;
  Plant p(sc);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(p.model().temperature(p.state(), j), 300.0);
  testing::run_plant(p, [](const Plant&) {});
  const Measurements m = p.measure();
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(p.model().temperature(p.state(), j), 300.0);
    EXPECT_NEAR(m.segments[j].natural_length_m, m.segments[j].deployed_length_m * (1.0 - 2e-6 * 10.0), 1e-9);
  }
}

//! A 5 km dumbbell of two 20 t bodies on an equatorial orbit, the Sun in the orbit plane, the
//! cylindrical shadow, thermal on, and a tether of 1/5000 of Kevlar's specific heat: its
//! temperature follows the radiation within ~0.5 s, while the bodies take the longitudinal
//! period 2 pi sqrt(m_r L / EA) = 179 s to answer.
core::Scenario fast_wire_dumbbell() {
  core::Scenario sc = testing::dumbbell(20e3, 20e3, 5000.0, 1800.0, 10.0, 0.1);
  sc.orbit.inclination_rad = 0.0;
  sc.orbit.sun_ecliptic_longitude_rad = 0.0;
  sc.environment.shadow_model = ShadowModel::cylindrical;
  sc.environment.thermal = true;
  sc.segments[0].material.specific_heat_J_per_kgK = 0.5;
  return sc;
}

// Entering the umbra the wire cools from ~340 K (broadside to the Sun at the terminator) to
// the Earth-IR equilibrium T_E (f alpha_bar/eps)^(1/4) ~ 185 K; Kevlar lengthens (CTE < 0) and,
// the ends having no time to move, the tension falls by EA CTE dT (1 + eps) -- T = EA (L/l_n - 1)
// at fixed L, eps = 0.3 % the strain. Measured over the first second after the crossing,
// with the tension's slope before it (the 179 s ringing left by the start) taken out:
// tolerance 1 %, for the ends' motion in that second (~1e-3 m, 0.07 %) and the residual
// curvature of the ringing.
TEST(ChainModel, TensionStepsByEaCteDtAtTheTerminator) {
  const core::Scenario sc = fast_wire_dumbbell();
  Plant p(sc);
  std::vector<double> time, tension, temperature, strain;
  testing::run_plant(p, [&](const Plant& pl) {
    const Measurements m = pl.measure();
    time.push_back(pl.time_s());
    tension.push_back(m.segments[0].tension_N);
    temperature.push_back(m.segments[0].temperature_K);
    strain.push_back(m.segments[0].length_m / m.segments[0].natural_length_m - 1.0);
  });
  ASSERT_FALSE(p.terminator_events().empty());
  const TerminatorEvent entry = p.terminator_events().front();
  ASSERT_EQ(entry.crossing, TerminatorCrossing::enter_umbra);
  std::size_t k0 = 0;  // last sample before the crossing
  while (time[k0 + 1] < entry.time_s) ++k0;
  const std::size_t before = k0 - 10, after = k0 + 10, settled = k0 + 50;  // 1 s either side; 5 s after
  const double slope = (tension[k0] - tension[before]) / (time[k0] - time[before]);
  const double step_N = tension[after] - tension[k0] - slope * (time[after] - time[k0]);
  const double dT_K = temperature[after] - temperature[k0];
  const double ea = core::axial_stiffness(sc.segments[0].material);
  const double expected_N = -ea * sc.segments[0].material.thermal_expansion_per_K * dT_K * (1.0 + strain[k0]);
  RecordProperty("tension_step_N", std::to_string(step_N));
  RecordProperty("expected_N", std::to_string(expected_N));
  RecordProperty("temperature_step_K", std::to_string(dT_K));
  EXPECT_LT(dT_K, -100.0);
  EXPECT_NEAR(step_N / expected_N, 1.0, 0.01);
  // Five seconds in, the wire sits at the eclipse equilibrium (f = 0.278 at 450 km): 1 K.
  EXPECT_NEAR(temperature[settled], 255.0 * std::pow(0.278, 0.25), 1.0);
}

}  // namespace
}  // namespace tecs::plant
