// The bare plant stepping across control ticks (Plant::run_free_to, `tecs sim` with dopri45):
// the same physics as tick by tick, in a fraction of the steps, with the terminator located
// inside the steps; and refused where it cannot hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tecs/core/constants.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/plant/plant.hpp"
#include "tree_paths.hpp"

namespace tecs::plant {
namespace {

using Method = core::IntegratorSettings::Method;

//! The shipped station keeping, every environment model on, one orbit (past one shadow).
core::Scenario one_orbit() {
  core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
  sc.simulation.duration_s = 5620.0;
  sc.environment.density_update = core::Environment::DensityUpdate::evaluation;
  return sc;
}

core::Scenario free_dopri45(core::Scenario sc) {
  sc.simulation.integrator.method = Method::dopri45;
  sc.simulation.integrator.relative_tolerance = 1e-14;
  sc.simulation.integrator.absolute_tolerance_m = 1e-9;
  return sc;
}

// Against RK4 at 0.1 s tick by tick (the same density at every stage): at every output
// (10 s) the Station's and the elevator's specific force agree to 1e-9 g, a tenth of the
// smallest level the paper reports (its "order of 1e-8 g"), and the elevator's place to
// 1e-5 m. bench/free_stepping_bench measures both against RK4 at 0.01 s: over three orbits
// RK4 0.1 s errs by 8e-10 g on the elevator, dopri45 at these tolerances by 9e-10 g. The
// terminator crossings are the same to 1e-6 s (each is located to 1e-6 s; RK4's by linear
// interpolation over a 0.1 s tick, ~1e-7 s). And it takes under 1/10 of the steps.
TEST(FreeStepping, MatchesTickByTickWithFewerSteps) {
  const core::Scenario rk4 = one_orbit();
  const core::Scenario dp = free_dopri45(rk4);
  Plant by_tick(rk4), free(dp);
  const std::size_t station = core::reference_body_index(rk4), elevator = station + 1;
  const std::int64_t per_output = by_tick.timing().ticks_per_output, ticks = by_tick.timing().ticks;
  double worst_station_g = 0.0, worst_elevator_g = 0.0, worst_position_m = 0.0;
  while (by_tick.tick() < ticks) {
    const std::int64_t next = std::min(ticks, by_tick.tick() + per_output);
    while (by_tick.tick() < next) by_tick.step();
    free.run_free_to(next);
    ASSERT_EQ(free.tick(), next);
    const Measurements a = by_tick.measure(), b = free.measure();
    auto force_g = [&](std::size_t i) {
      return (a.bodies[i].specific_force_sbrf_m_per_s2 - b.bodies[i].specific_force_sbrf_m_per_s2).cwiseAbs().maxCoeff() /
             core::kStandardGravity_m_per_s2;
    };
    worst_station_g = std::max(worst_station_g, force_g(station));
    worst_elevator_g = std::max(worst_elevator_g, force_g(elevator));
    worst_position_m = std::max(worst_position_m, (a.bodies[elevator].position_cmrf_m - b.bodies[elevator].position_cmrf_m).norm());
  }
  RecordProperty("station_g", std::to_string(worst_station_g * 1e12) + " pg");
  RecordProperty("elevator_g", std::to_string(worst_elevator_g * 1e12) + " pg");
  EXPECT_LT(worst_station_g, 1e-9);
  EXPECT_LT(worst_elevator_g, 1e-9);
  EXPECT_LT(worst_position_m, 1e-5);

  const auto& ea = by_tick.terminator_events();
  const auto& eb = free.terminator_events();
  ASSERT_GE(ea.size(), 3u) << "one orbit crosses into the penumbra, the umbra and out";
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].crossing, eb[i].crossing);
    EXPECT_NEAR(ea[i].time_s, eb[i].time_s, 1e-6) << "crossing " << i;
  }
  EXPECT_LT(free.integrator().stats().accepted_steps * 10, by_tick.integrator().stats().accepted_steps);
}

// From a free run back to ticks: step() continues from the state the free run left.
TEST(FreeStepping, TickByTickMayFollow) {
  core::Scenario sc = free_dopri45(one_orbit());
  sc.simulation.duration_s = 100.0;
  Plant mixed(sc), by_tick(sc);
  mixed.run_free_to(500);
  for (int i = 0; i < 500; ++i) by_tick.step();
  for (int i = 0; i < 500; ++i) {
    mixed.step();
    by_tick.step();
  }
  EXPECT_EQ(mixed.tick(), 1000);
  const double gap_m = (mixed.measure().bodies[2].position_cmrf_m - by_tick.measure().bodies[2].position_cmrf_m).norm();
  EXPECT_LT(gap_m, 1e-6);
}

// Refused, with what is missing named: a method without a free stepper, a density held per
// tick, actuators that move.
TEST(FreeStepping, RefusedWhereItCannotHold) {
  auto message = [](const core::Scenario& sc, const ActuatorCommands* commands) {
    Plant plant(sc);
    if (commands) plant.apply(*commands);
    try {
      plant.run_free_to(10);
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  EXPECT_NE(message(one_orbit(), nullptr).find("dopri45"), std::string::npos);
  core::Scenario held = free_dopri45(one_orbit());
  held.environment.density_update = core::Environment::DensityUpdate::tick;
  EXPECT_NE(message(held, nullptr).find("density_update: evaluation"), std::string::npos);
  const core::Scenario dp = free_dopri45(one_orbit());
  ActuatorCommands reeling = Plant(dp).actuators().zero_commands();
  reeling.reel_rate_m_per_s[0] = 0.01;
  EXPECT_NE(message(dp, &reeling).find("actuators move"), std::string::npos);
}

}  // namespace
}  // namespace tecs::plant
