// The plant's environment switches: each model on or off by itself, and none reported missing.
#include <gtest/gtest.h>

#include "test_systems.hpp"

namespace tecs::plant {
namespace {

core::Scenario chain_with(bool drag, bool tether_drag, bool thermal) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.orbit.sun_ecliptic_longitude_rad = 90.0 * core::kDegToRad;
  for (auto& b : sc.bodies) b.frontal_area_m2 = 10.0;
  sc.bodies[1].frontal_area_m2 = 2700.0;
  sc.environment.drag = drag;
  sc.environment.tether_drag = tether_drag;
  sc.environment.thermal = thermal;
  return sc;
}

//! Non-gravitational force on each body [N] of the initial state, and the temperatures after 10 s.
struct Outcome {
  std::vector<Eigen::Vector3d> forces;
  std::vector<double> temperatures;
};
Outcome outcome(const core::Scenario& sc) {
  Plant p(sc);
  ChainEvaluation ev;
  p.model().evaluate(0.0, p.state(), ev);
  testing::run_plant(p, [](const Plant&) {});
  std::vector<double> t;
  for (std::size_t j = 0; j < 3; ++j) t.push_back(p.model().temperature(p.state(), j));
  return {ev.nongravitational_force_N, t};
}

// Body drag changes the Station's force; tether drag alone loads even the bodies' ends; thermal
// alone moves the temperatures off 290 K; with all off nothing but the tensions acts.
TEST(Plant, EachModelSwitchesOnByItself) {
  const Outcome none = outcome(chain_with(false, false, false));
  const Outcome drag = outcome(chain_with(true, false, false));
  const Outcome tether = outcome(chain_with(false, true, false));
  const Outcome thermal = outcome(chain_with(false, false, true));
  EXPECT_GT((drag.forces[1] - none.forces[1]).norm(), 0.1);     // ~0.3 N on the Station
  EXPECT_GT((tether.forces[3] - none.forces[3]).norm(), 1e-5);  // upper platform, half of 9 km of wire
  EXPECT_EQ((thermal.forces[1] - none.forces[1]).norm(), 0.0);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(none.temperatures[j], 290.0);
    EXPECT_EQ(drag.temperatures[j], 290.0);
    EXPECT_NE(thermal.temperatures[j], 290.0);
  }
}

}  // namespace
}  // namespace tecs::plant
