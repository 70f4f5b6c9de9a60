#pragma once
// Scenarios built in code for tests: a dumbbell, a single body, the paper's chain.

#include <cmath>
#include <string>
#include <vector>

#include "tecs/core/constants.hpp"
#include "tecs/core/scenario.hpp"

namespace tecs::testing {

//! Bare scenario: 450 km, 28.5 deg, point-mass gravity, RK4, no bodies yet.
inline core::Scenario base_scenario(double duration_s, double control_rate_Hz, double step_s) {
  core::Scenario sc;
  sc.name = "test";
  sc.orbit.altitude_m = 450e3;
  sc.orbit.inclination_rad = 28.5 * core::kDegToRad;
  sc.environment.j2 = false;
  sc.simulation.duration_s = duration_s;
  sc.simulation.control_rate_Hz = control_rate_Hz;
  sc.simulation.output_interval_s = 1.0 / control_rate_Hz;
  sc.simulation.integrator.step_s = step_s;
  return sc;
}

inline core::Body body(const std::string& name, double mass_kg) {
  core::Body b;
  b.name = name;
  b.mass_kg = mass_kg;
  return b;
}

inline core::Segment segment(const std::string& name, std::size_t lower, double natural_length_m) {
  core::Segment s;
  s.name = name;
  s.lower = lower;
  s.upper = lower + 1;
  s.natural_length_m = natural_length_m;
  return s;
}

//! Two bodies on one Kevlar segment (Table 1), along the local vertical at equilibrium.
inline core::Scenario dumbbell(double lower_kg, double upper_kg, double natural_length_m, double duration_s, double control_rate_Hz,
                               double step_s) {
  core::Scenario sc = base_scenario(duration_s, control_rate_Hz, step_s);
  sc.bodies = {body("lower", lower_kg), body("upper", upper_kg)};
  sc.segments = {segment("tether", 0, natural_length_m)};
  return sc;
}

//! The paper's four bodies and three segments (Description of the System, Numerical Results).
inline core::Scenario paper_chain(double duration_s, double control_rate_Hz, double step_s) {
  core::Scenario sc = base_scenario(duration_s, control_rate_Hz, step_s);
  sc.bodies = {body("lower_platform", 10e3), body("station", 306e3), body("elevator", 5e3), body("upper_platform", 10e3)};
  sc.bodies[2].crawler = core::ActuatorLimits{2.0, 0.01};
  sc.segments = {segment("lower_tether", 0, 10500.0), segment("upper_inner", 1, 1000.0), segment("upper_outer", 2, 9000.0)};
  sc.segments[0].reel = core::Reel{1, core::ActuatorLimits{1.0, 0.1}};
  sc.segments[2].reel = core::Reel{3, core::ActuatorLimits{1.0, 0.1}};
  return sc;
}

}  // namespace tecs::testing
