// The elastic-stretch correction of a maneuver.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tecs/core/constants.hpp"

#include "sensor_frames.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/stretch_correction.hpp"
#include "test_scenarios.hpp"

namespace tecs::controllers {
namespace {

// The paper's crawl, 1 km -> 5 km. The Station–elevator segment carries ~396 N now and
// ~470 N at 5 km (the elevator's own gravity-gradient load 5 t * 3 Omega^2 * 5 km = 94 N on top
// of the upper platform's ~376 N), so its stretch grows from 6.4 m to ~38 m: the natural travel
// is not 4000 m but ~3962 m. Hand arithmetic to 1 m; the equilibrium after the travel is at
// 5000 m to the solver's 1e-6 m.
TEST(StretchCorrection, PaperCrawlTravelsLessThanTheDistanceGained) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const ChainParameters chain = chain_parameters(sc);
  const core::SensorFrame now = testing::equilibrium_frame(sc);
  const StretchCorrection c = correct_for_stretch(sc, chain, now, 5000.0, true);
  EXPECT_NEAR(c.distance_before_m, 1006.44, 0.01);
  EXPECT_NEAR(c.distance_after_m, 5000.0, 1e-6);
  EXPECT_NEAR(c.natural_travel_m, 3962.0, 1.0);
  EXPECT_LT(c.iterations, 10);
}

// The same natural travel from a model of this test's own, not the library's solver: the chain
// hanging in the linear gravity gradient of a circular orbit. A body z above the centre of mass
// is pulled up by 3 Omega^2 m z (Omega^2 = mu / r^3 at 450 km), so a segment carries the pull of
// every body above it, T_j = sum_{i > j} 3 Omega^2 m_i (z_i - z_cm), and stretches to
// L_j = l_j (1 + T_j / EA); iterated to a fixed point (the stretch is 1e-3 of the lengths), then
// the travel D that puts the elevator at 5000 m found by bisection (segment 1 gets +D, segment
// 2 -D, the lower tether +D m3/m1). The library solves the exact inverse-square equilibrium
// about the orbital centre; the linear gradient differs from it at second order, z/R ~ 1.5e-3
// of the tensions, i.e. ~6 cm of the ~38 m of stretch at 5 km: 0.15 m of tolerance.
TEST(StretchCorrection, AgreesWithALinearGravityGradientChain) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const ChainParameters chain = chain_parameters(sc);
  const StretchCorrection c = correct_for_stretch(sc, chain, testing::equilibrium_frame(sc), 5000.0, true);
  const double r = core::kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  const double tidal = 3.0 * core::kEarthMu_m3_per_s2 / (r * r * r);  // 3 Omega^2 [1/s^2]
  const std::vector<double> m = {10e3, 306e3, 5e3, 10e3};
  const double ea = chain.axial_stiffness_N[1];
  // Station-elevator distance of the chain with natural lengths l at equilibrium.
  auto distance = [&](const std::vector<double>& l) {
    std::vector<double> length = l;
    for (int it = 0; it < 200; ++it) {
      std::vector<double> z(4, 0.0);  // heights above the lowest body
      for (std::size_t j = 0; j < 3; ++j) z[j + 1] = z[j] + length[j];
      double cm = 0.0, mass = 0.0;
      for (std::size_t i = 0; i < 4; ++i) {
        cm += m[i] * z[i];
        mass += m[i];
      }
      cm /= mass;
      for (std::size_t j = 0; j < 3; ++j) {
        double tension = 0.0;
        for (std::size_t i = j + 1; i < 4; ++i) tension += tidal * m[i] * (z[i] - cm);
        length[j] = l[j] * (1.0 + tension / ea);
      }
    }
    return length[1];
  };
  EXPECT_NEAR(distance({10500.0, 1000.0, 9000.0}), c.distance_before_m, 0.02);
  double lo = 3000.0, hi = 4500.0;
  for (int it = 0; it < 60; ++it) {
    const double d = 0.5 * (lo + hi);
    (distance({10500.0 + 0.5 * d, 1000.0 + d, 9000.0 - d}) < 5000.0 ? lo : hi) = d;
  }
  EXPECT_NEAR(c.natural_travel_m, 0.5 * (lo + hi), 0.15);
  RecordProperty("linear_model_travel_m", std::to_string(0.5 * (lo + hi)));
  RecordProperty("library_travel_m", std::to_string(c.natural_travel_m));
}

// A target beyond the tether, or not a number, is refused with the reach named.
TEST(StretchCorrection, RefusesATargetBeyondTheTether) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const ChainParameters chain = chain_parameters(sc);
  const core::SensorFrame now = testing::equilibrium_frame(sc);
  try {
    correct_for_stretch(sc, chain, now, 12000.0, true);
    FAIL();
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond the tether"), std::string::npos) << e.what();
  }
  EXPECT_THROW(correct_for_stretch(sc, chain, now, std::nan(""), true), ControlError);
  EXPECT_THROW(correct_for_stretch(sc, chain, now, -5.0, true), ControlError);
}

}  // namespace
}  // namespace tecs::controllers
