// Drag on the bodies and on the tether segments (Eq. 1's F_d), against hand arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "tecs/core/orbit_geometry.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/plant/aerodynamic_drag.hpp"
#include "tecs/plant/earth_rotation.hpp"
#include "test_systems.hpp"
#include "tree_paths.hpp"

namespace tecs::plant {
namespace {

constexpr double kR = core::kEarthEquatorialRadius_m + 450e3;
constexpr double kOmegaE = core::kEarthRotationRate_rad_per_s;

//! The Station alone on the paper's orbit, at the ascending node, drag on.
core::Scenario station_alone() {
  core::Scenario sc = testing::base_scenario(1.0, 10.0, 0.1);
  sc.bodies = {testing::body("station", 306e3)};
  sc.bodies[0].frontal_area_m2 = 2700.0;
  sc.bodies[0].drag_coefficient = 2.2;
  sc.orbit.sun_ecliptic_longitude_rad = 90.0 * core::kDegToRad;
  sc.environment.drag = true;
  return sc;
}

// The Station at 450 km, 28.5 deg, at the ascending node (r along X, v = v (cos i Y + sin i Z)):
// the air there moves at omega_E R along Y, so by hand
//   |v_rel|^2 = v^2 - 2 v omega_E R cos i + (omega_E R)^2 = (7206.0 m/s)^2,
//   |F| = 1/2 rho Cd A |v_rel|^2 = rho x 1.5425e11 m^4/s^2 (Cd A = 5940 m^2),
// with rho the Jacchia-Roberts density at that point (about 2e-12 kg/m^3 for F10.7 = 150);
// and F is along -v_rel. Tolerances: 1e-9 relative (the same arithmetic in another order).
TEST(AerodynamicDrag, StationAt450kmAgainstHandArithmetic) {
  const core::Scenario sc = station_alone();
  Plant p(sc);
  const Eigen::Vector3d r = p.model().position(p.state(), 0);
  const Eigen::Vector3d v = p.model().velocity(p.state(), 0);
  ASSERT_NEAR(r.normalized().x(), 1.0, 1e-12);
  const double speed = v.norm();
  const double v_rel2 = speed * speed - 2.0 * speed * kOmegaE * kR * std::cos(sc.orbit.inclination_rad) + (kOmegaE * kR) * (kOmegaE * kR);
  EXPECT_NEAR(std::sqrt(v_rel2), 7206.0, 1.0);
  const double rho = p.environment().air_density_kg_per_m3(r, 0.0);
  EXPECT_GT(rho, 1e-12);
  EXPECT_LT(rho, 4e-12);
  const double expected_N = 0.5 * rho * 2.2 * 2700.0 * v_rel2;

  ChainEvaluation ev;
  p.model().evaluate(0.0, p.state(), ev);
  const Eigen::Vector3d f = ev.nongravitational_force_N[0];  // what the accelerometer divides by m
  EXPECT_NEAR(f.norm() / expected_N, 1.0, 1e-9);
  const Eigen::Vector3d v_rel = v - corotating_air_velocity(r);
  EXPECT_NEAR(f.normalized().dot(-v_rel.normalized()), 1.0, 1e-12);  // opposes the relative velocity
  RecordProperty("drag_N", std::to_string(f.norm()));
}

// Drag opposes the flow at any point of the orbit, and is zero without area or without drag.
TEST(AerodynamicDrag, OpposesTheRelativeVelocityAlongTheOrbit) {
  core::Scenario sc = station_alone();
  for (double u_deg = 0.0; u_deg < 360.0; u_deg += 45.0) {
    sc.orbit.argument_of_latitude_rad = u_deg * core::kDegToRad;
    Plant p(sc);
    ChainEvaluation ev;
    p.model().evaluate(0.0, p.state(), ev);
    const Eigen::Vector3d v_rel = p.model().velocity(p.state(), 0) - corotating_air_velocity(p.model().position(p.state(), 0));
    EXPECT_NEAR(ev.nongravitational_force_N[0].normalized().dot(-v_rel.normalized()), 1.0, 1e-12) << u_deg;
  }
  sc.environment.drag = false;
  Plant off(sc);
  ChainEvaluation ev;
  off.model().evaluate(0.0, off.state(), ev);
  EXPECT_EQ(ev.nongravitational_force_N[0].norm(), 0.0);
}

// Held (environment.density_update: tick, the default): the density of the tick's start state
// is used until the next tick, so at that state the force is the fresh one, bit for bit, and
// elsewhere it is 1/2 rho_held Cd A |v_rel| v_rel: the fresh force times rho_held / rho_there
// (1e-12 relative: the same arithmetic in another order).
TEST(AerodynamicDrag, HeldDensityIsTheTickStartsUntilTheNextTick) {
  core::Scenario fresh_sc = station_alone();
  fresh_sc.environment.density_update = core::Environment::DensityUpdate::evaluation;
  const Plant held(station_alone());
  const Plant fresh(fresh_sc);
  ChainEvaluation a, b;
  held.model().evaluate(0.0, held.state(), a);
  fresh.model().evaluate(0.0, fresh.state(), b);
  EXPECT_EQ(a.nongravitational_force_N[0], b.nongravitational_force_N[0]);

  Eigen::VectorXd moved = held.state();
  moved.head<3>() *= (kR + 20e3) / kR;  // 20 km higher: the air is about 1.5 times thinner
  const double t_s = 0.05;
  held.model().evaluate(t_s, moved, a);
  fresh.model().evaluate(t_s, moved, b);
  const double rho_held = held.environment().air_density_kg_per_m3(held.model().position(held.state(), 0), 0.0);
  const double rho_there = fresh.environment().air_density_kg_per_m3(moved.head<3>(), t_s);
  ASSERT_GT(rho_held / rho_there, 1.2);
  EXPECT_NEAR(a.nongravitational_force_N[0].norm() / b.nongravitational_force_N[0].norm(), rho_held / rho_there,
              1e-12 * rho_held / rho_there);
  EXPECT_NEAR(a.nongravitational_force_N[0].normalized().dot(b.nongravitational_force_N[0].normalized()), 1.0, 1e-12);
}

// The shipped station keeping (drag on every body, here on the tethers too) for one orbit at
// 10 Hz, the density held over each tick against evaluated at every derivative evaluation, with
// each integrator (dopri45 reuses its last stage and abm4 its history across ticks, so there a
// tick's start sees the previous hold too). The accelerations on the Station and the elevator
// differ by less than 1e-3 of the smallest level the paper reports for each component (Figs. 4
// and 5: Station front and side 1e-8 g, longitudinal dc 3.6e-7 g; elevator front 1e-7 g, side
// 1e-8 g, longitudinal harmonic 1e-6 g), so no figure could show it. Measured: at most 2.3e-10 g
// (the elevator's longitudinal, RK4; 4e-10 g over three orbits, the same order as halving the
// RK4 step, 2e-10 g); the Station's at most 4e-12 g.
struct Watched {
  std::string body;
  Eigen::Vector3d limit_g;  // front, side, longitudinal: 1e-3 of the paper's level
};

//! Per watched body, the largest |held - evaluated| of each SBRF component over one orbit [g].
std::vector<Eigen::Vector3d> held_against_evaluated(core::IntegratorSettings::Method method, const std::vector<Watched>& watched) {
  core::Scenario held_sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
  held_sc.environment.tether_drag = true;
  held_sc.simulation.integrator.method = method;
  EXPECT_EQ(held_sc.environment.density_update, core::Environment::DensityUpdate::tick);  // the default
  core::Scenario fresh_sc = held_sc;
  fresh_sc.environment.density_update = core::Environment::DensityUpdate::evaluation;
  Plant held(held_sc), fresh(fresh_sc);
  constexpr double g0 = 9.80665;
  std::vector<Eigen::Vector3d> worst(watched.size(), Eigen::Vector3d::Zero());
  const int ticks_per_orbit = 56000;  // 5600 s, the orbit at 450 km (94 min)
  for (int k = 1; k <= ticks_per_orbit; ++k) {
    held.step();
    fresh.step();
    if (k % 10 != 0) continue;  // every second
    const Measurements a = held.measure(), b = fresh.measure();
    for (std::size_t w = 0; w < watched.size(); ++w) {
      const std::size_t i = held_sc.body_index(watched[w].body).value();
      const Eigen::Vector3d d = (a.bodies[i].specific_force_sbrf_m_per_s2 - b.bodies[i].specific_force_sbrf_m_per_s2).cwiseAbs() / g0;
      worst[w] = worst[w].cwiseMax(d);
    }
  }
  return worst;
}

TEST(AerodynamicDrag, HoldingTheDensityOverATickIsInvisibleInThePapersFigures) {
  using Method = core::IntegratorSettings::Method;
  const std::vector<Watched> watched = {{"station", {1e-11, 1e-11, 3.6e-10}}, {"elevator", {1e-10, 1e-11, 1e-9}}};
  for (const auto& [method, name] :
       std::vector<std::pair<Method, std::string>>{{Method::rk4, "rk4"}, {Method::dopri45, "dopri45"}, {Method::abm4, "abm4"}}) {
    const std::vector<Eigen::Vector3d> worst = held_against_evaluated(method, watched);
    for (std::size_t w = 0; w < watched.size(); ++w) {
      const char* axis[] = {"front", "side", "longitudinal"};
      for (int c = 0; c < 3; ++c) {
        EXPECT_LT(worst[w][c], watched[w].limit_g[c]) << name << ": " << watched[w].body << " " << axis[c];
      }
      EXPECT_GT(worst[w].z(), 0.0) << name << ": the two runs should differ at all";
      RecordProperty(name + "_" + watched[w].body + "_max_difference_g", std::to_string(worst[w].maxCoeff()));
    }
  }
}

// A segment feels only the flow across it, half of its load on each end: along the flow it
// feels nothing; across it, each end gets 1/2 rho Cd d (L/2) v^2 (here both ends at one
// density: 1e-12 relative).
TEST(AerodynamicDrag, TetherFeelsTheCrossFlowHalfOnEachEnd) {
  core::Scenario sc = station_alone();
  const auto env = std::make_shared<const EnvironmentModel>(sc);
  const AerodynamicDrag drag(env, {{0.0, "a"}, {0.0, "b"}}, {{2.2 * 2e-3}});
  const Eigen::Vector3d r0(kR, 0.0, 0.0);
  const Eigen::Vector3d air = corotating_air_velocity(r0);
  const Eigen::Vector3d flow(0.0, 7500.0, 0.0);  // relative to the air
  // Along the flow: a 1 km segment lying along Y (the two ends' air differs by omega_E x 1 km
  // along -X: a cross-flow of 0.07 m/s, (0.07/7500)^2 ~ 1e-10 of the full load).
  {
    const Eigen::Vector3d r1 = r0 + Eigen::Vector3d(0.0, 1000.0, 0.0);
    const Eigen::Vector3d p[2] = {r0, r1}, v[2] = {air + flow, corotating_air_velocity(r1) + flow};
    Eigen::Vector3d f[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    drag.add_forces({0.0, p, v}, f);
    const double full = 0.5 * env->air_density_kg_per_m3(r0, 0.0) * 2.2 * 2e-3 * 500.0 * 7500.0 * 7500.0;
    EXPECT_LT(f[0].norm(), 1e-9 * full);
  }
  // Across the flow: a 1 km segment along Z (vertical offset 0: both ends at one height).
  {
    const Eigen::Vector3d r1 = r0 + Eigen::Vector3d(0.0, 0.0, 1000.0);
    const Eigen::Vector3d p[2] = {r0, r1}, v[2] = {air + flow, corotating_air_velocity(r1) + flow};
    Eigen::Vector3d f[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    drag.add_forces({0.0, p, v}, f);
    for (int e = 0; e < 2; ++e) {
      const double rho = env->air_density_kg_per_m3(p[e], 0.0);
      EXPECT_NEAR(f[e].norm() / (0.5 * rho * 2.2 * 2e-3 * 500.0 * 7500.0 * 7500.0), 1.0, 1e-12) << e;
      EXPECT_NEAR(f[e].normalized().dot(-flow.normalized()), 1.0, 1e-12);
    }
  }
}

// Below the atmosphere model's 90 km floor the force is refused, naming the body and the time.
TEST(AerodynamicDrag, BodyBelowTheModelsFloorIsNamed) {
  const auto env = std::make_shared<const EnvironmentModel>(station_alone());
  const AerodynamicDrag drag(env, {{10.0, "high"}, {10.0, "low"}}, {});
  const Eigen::Vector3d p[2] = {{kR, 0, 0}, {core::kEarthEquatorialRadius_m + 80e3, 0, 0}};
  const Eigen::Vector3d v[2] = {{0, 7600, 0}, {0, 7600, 0}};
  Eigen::Vector3d f[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  try {
    drag.add_forces({12.5, p, v}, f);
    FAIL() << "a body at 80 km was accepted";
  } catch (const std::domain_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("body 1 (low) at t = 12.5"), std::string::npos) << what;
    EXPECT_NE(what.find("below the model's 90 km floor"), std::string::npos) << what;
  }
}

// Held: a tick start below the floor holds nothing (no throw there), and the evaluation that
// needs the density names the body, as without the hold.
TEST(AerodynamicDrag, BodyBelowTheFloorAtATicksStartIsNamedByTheNextEvaluation) {
  const auto env = std::make_shared<const EnvironmentModel>(station_alone());
  AerodynamicDrag drag(env, {{10.0, "high"}, {10.0, "low"}}, {});
  const Eigen::Vector3d up[2] = {{kR, 0, 0}, {kR - 10e3, 0, 0}};
  const Eigen::Vector3d down[2] = {{kR, 0, 0}, {core::kEarthEquatorialRadius_m + 80e3, 0, 0}};
  const Eigen::Vector3d v[2] = {{0, 7600, 0}, {0, 7600, 0}};
  Eigen::Vector3d f[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  drag.hold_environment({0.0, up, v});
  EXPECT_NO_THROW(drag.hold_environment({12.5, down, v}));
  try {
    drag.add_forces({12.5, down, v}, f);
    FAIL() << "a body at 80 km was accepted";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("body 1 (low) at t = 12.5"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(drag.add_forces({12.5, up, v}, f));  // evaluated afresh, not the earlier hold
}

}  // namespace
}  // namespace tecs::plant
