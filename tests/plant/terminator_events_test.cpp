// Terminator crossings of a circular orbit at 450 km with the Sun in the orbit plane, against
// the geometry of the shadow.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tecs/core/orbit_geometry.hpp"
#include "tecs/plant/sun_ephemeris.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

constexpr double kRe = core::kEarthEquatorialRadius_m;
constexpr double kR = kRe + 450e3;

//! One body on the equator at 450 km (point-mass gravity), the Sun fixed at ecliptic longitude
//! 0 (the March equinox: +X, in the equatorial plane, so in the orbit plane), one orbit from
//! the subsolar point, 1 s ticks.
core::Scenario in_plane_orbit(ShadowModel shadow) {
  core::Scenario sc = testing::base_scenario(5620.0, 1.0, 1.0);
  sc.bodies = {testing::body("station", 306e3)};
  sc.orbit.inclination_rad = 0.0;
  sc.orbit.sun_ecliptic_longitude_rad = 0.0;
  sc.environment.shadow_model = shadow;
  return sc;
}

//! The crossings are these, in this order.
void expect_crossings(const std::vector<TerminatorEvent>& events, const std::vector<TerminatorCrossing>& kinds) {
  ASSERT_EQ(events.size(), kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) EXPECT_EQ(events[i].crossing, kinds[i]) << i;
}

std::vector<TerminatorEvent> one_orbit(ShadowModel shadow, double& sun_distance_m) {
  Plant p(in_plane_orbit(shadow));
  sun_distance_m = p.environment().sun(0.0).distance_m;
  testing::run_plant(p, [](const Plant&) {});
  return p.terminator_events();
}

//! phi (from the anti-sun direction) at which the conical margin c - target vanishes, with the
//! parallax of a Sun at distance d: c = phi - atan2(R sin phi, d + R cos phi), and the Sun's
//! apparent radius a = asin(R_sun / |r_sun - r|) depending on phi too.
double boundary_angle(double d, bool umbra) {
  const double b = std::asin(kRe / kR);
  double phi = b;
  for (int i = 0; i < 50; ++i) {
    const double distance = std::hypot(d + kR * std::cos(phi), kR * std::sin(phi));
    const double a = std::asin(kSunRadius_m / distance);
    phi = (umbra ? b - a : b + a) + std::atan2(kR * std::sin(phi), d + kR * std::cos(phi));
  }
  return phi;
}

// Cylinder: in shadow while the angle phi from the anti-sun direction has R sin(phi) < Re, so
// the eclipse lasts 2 asin(Re/R) / n = 2155.2 s (n the Keplerian rate: one body, point-mass
// gravity). Tolerance 0.01 s: RK4 at 1 s keeps the phase to ~1e-9 rad, and the crossing
// interpolation between 1 s samples of a smooth margin is good to ~1e-4 s.
TEST(TerminatorEvents, CylindricalEclipseDurationAt450km) {
  double d = 0.0;
  const auto events = one_orbit(ShadowModel::cylindrical, d);
  expect_crossings(events, {TerminatorCrossing::enter_umbra, TerminatorCrossing::leave_umbra});
  ASSERT_EQ(events.size(), 2u);
  const double n = core::kepler_mean_motion(kR);
  const double expected_s = 2.0 * std::asin(kRe / kR) / n;
  RecordProperty("eclipse_s", std::to_string(events[1].time_s - events[0].time_s));
  RecordProperty("expected_s", std::to_string(expected_s));
  EXPECT_NEAR(events[1].time_s - events[0].time_s, expected_s, 0.01);
  EXPECT_NEAR(0.5 * (events[0].time_s + events[1].time_s), 3.14159265358979 / n, 0.01);  // centred on the anti-sun point
}

// Cones: penumbra entry, umbra entry, umbra exit, penumbra exit, symmetric about the anti-sun
// point, at the angles where c = b + a and c = b - a (about 2 asin(R_sun/d)/n = 8.3 s of
// penumbra each side). Tolerance 0.01 s as above.
TEST(TerminatorEvents, ConicalUmbraAndPenumbraAt450km) {
  double d = 0.0;
  const auto e = one_orbit(ShadowModel::conical, d);
  expect_crossings(e, {TerminatorCrossing::enter_penumbra, TerminatorCrossing::enter_umbra, TerminatorCrossing::leave_umbra,
                       TerminatorCrossing::leave_penumbra});
  ASSERT_EQ(e.size(), 4u);
  const double n = core::kepler_mean_motion(kR);
  const double umbra_s = 2.0 * boundary_angle(d, true) / n;
  const double shadow_s = 2.0 * boundary_angle(d, false) / n;
  RecordProperty("umbra_s", std::to_string(e[2].time_s - e[1].time_s));
  RecordProperty("expected_umbra_s", std::to_string(umbra_s));
  RecordProperty("shadow_s", std::to_string(e[3].time_s - e[0].time_s));
  RecordProperty("expected_shadow_s", std::to_string(shadow_s));
  RecordProperty("penumbra_each_side_s", std::to_string(e[1].time_s - e[0].time_s));
  EXPECT_NEAR(e[2].time_s - e[1].time_s, umbra_s, 0.01);
  EXPECT_NEAR(e[3].time_s - e[0].time_s, shadow_s, 0.01);
  EXPECT_NEAR(e[1].time_s - e[0].time_s, 0.5 * (shadow_s - umbra_s), 0.01);
  EXPECT_NEAR(e[1].time_s - e[0].time_s, 8.3, 0.2);
}

// The watch reports nothing without a crossing, and orders two crossings of one interval.
TEST(TerminatorEvents, WatchOrdersCrossingsWithinOneSample) {
  TerminatorWatch w(ShadowModel::conical);
  w.start(0.0, {1.0, 2.0});
  w.advance(1.0, {0.5, 1.5});
  EXPECT_TRUE(w.events().empty());
  w.advance(2.0, {-1.5, -0.5});  // both boundaries crossed: penumbra at 1.25 s, umbra at 1.75 s
  ASSERT_EQ(w.events().size(), 2u);
  EXPECT_EQ(w.events()[0].crossing, TerminatorCrossing::enter_penumbra);
  EXPECT_DOUBLE_EQ(w.events()[0].time_s, 1.25);
  EXPECT_EQ(w.events()[1].crossing, TerminatorCrossing::enter_umbra);
  EXPECT_DOUBLE_EQ(w.events()[1].time_s, 1.75);
  EXPECT_EQ(to_string(w.events()[1].crossing), "enter_umbra");
}

// Sunward samples are lit; from one, no crossing unless the next sample is in shadow (which
// the orbit never does: the shadow begins 21 deg past the terminator plane at 450 km), then
// placed at the sunward sample.
TEST(TerminatorEvents, WatchAfterSunwardSamples) {
  TerminatorWatch w(ShadowModel::conical);
  w.advance_sunward(0.0);
  w.advance(1.0, {0.5, 1.5});
  w.advance_sunward(2.0);
  EXPECT_TRUE(w.events().empty());
  w.advance(3.0, {-0.5, 0.5});
  ASSERT_EQ(w.events().size(), 1u);
  EXPECT_EQ(w.events()[0].crossing, TerminatorCrossing::enter_penumbra);
  EXPECT_DOUBLE_EQ(w.events()[0].time_s, 2.0);
  w.advance_sunward(4.0);  // from the penumbra straight to sunward: it was left by then
  ASSERT_EQ(w.events().size(), 2u);
  EXPECT_EQ(w.events()[1].crossing, TerminatorCrossing::leave_penumbra);
  EXPECT_DOUBLE_EQ(w.events()[1].time_s, 4.0);
}

}  // namespace
}  // namespace tecs::plant
