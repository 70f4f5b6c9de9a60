// Tethers with mass as lumped beads (core/bead_chain.hpp): the expanded chain's layout, its
// mass and centre of mass against the continuous tethers', and its equilibrium.
#include <gtest/gtest.h>

#include <numeric>

#include "tecs/core/bead_chain.hpp"
#include "tecs/core/constants.hpp"
#include "tecs/core/radial_equilibrium.hpp"
#include "tecs/core/signals.hpp"
#include "test_scenarios.hpp"

namespace tecs::core {
namespace {

Scenario paper_with_beads(std::size_t lower, std::size_t inner, std::size_t outer) {
  Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.segments[0].beads = lower;
  sc.segments[1].beads = inner;
  sc.segments[2].beads = outer;
  sc.initial.centre_of_mass_at_station = true;
  return sc;
}

double total_mass_kg(const Scenario& sc) {
  return std::accumulate(sc.bodies.begin(), sc.bodies.end(), 0.0, [](double m, const Body& b) { return m + b.mass_kg; });
}

// No beads: the expansion is the scenario itself.
TEST(BeadChain, NoBeadsIsTheScenario) {
  const Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const BeadChain b = expand_beads(sc);
  EXPECT_FALSE(b.has_beads);
  ASSERT_EQ(b.chain.bodies.size(), sc.bodies.size());
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) EXPECT_EQ(b.chain.bodies[i].mass_kg, sc.bodies[i].mass_kg);
  EXPECT_EQ(b.body_node, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(b.sensed_link, (std::vector<std::size_t>{0, 1, 2}));
}

// Layout: N beads and N + 1 equal links per segment, bodies at their nodes, each segment's
// sensor on its Station end; the chain's mass is the bodies' plus mu l_0 of every beaded
// tether, exactly (the lumping moves mass, it does not make or lose any).
TEST(BeadChain, LayoutAndMass) {
  const Scenario sc = paper_with_beads(3, 2, 0);
  const BeadChain b = expand_beads(sc);
  EXPECT_TRUE(b.has_beads);
  EXPECT_EQ(b.chain.bodies.size(), 4u + 3u + 2u);
  EXPECT_EQ(b.body_node, (std::vector<std::size_t>{0, 4, 7, 8}));
  EXPECT_EQ(b.link_count, (std::vector<std::size_t>{4, 3, 1}));
  EXPECT_EQ(b.first_link, (std::vector<std::size_t>{0, 4, 7}));
  EXPECT_EQ(b.sensed_link, (std::vector<std::size_t>{3, 4, 7})) << "the lower tether's top link, the upper tethers' bottom";
  EXPECT_EQ(b.chain.bodies[2].name, "lower_tether.bead2");
  EXPECT_DOUBLE_EQ(*b.chain.segments[1].natural_length_m, 10500.0 / 4.0);
  const double mu = sc.segments[0].material.linear_density_kg_per_m;
  EXPECT_NEAR(total_mass_kg(b.chain), total_mass_kg(sc) + mu * (10500.0 + 1000.0), 1e-9);
  EXPECT_NEAR(b.chain.bodies[1].mass_kg, mu * 10500.0 / 4.0, 1e-12);
  EXPECT_NEAR(b.chain.bodies[4].mass_kg, 306e3 + mu * (10500.0 / 8.0 + 1000.0 / 6.0), 1e-9) << "the Station carries two half links";
}

// The equilibrium's CM: the nodes' mass-weighted mean height is 0 by construction; the same
// CM computed as the paper would, bodies plus each tether a uniform rod between its bodies
// (mu l_0 at the midpoint), is within 0.1 mm of it (the lumping is symmetric about each
// midpoint; what remains is the stretch's small non-uniformity along a tether), and the
// Station sits on it. Without beads that CM would be 7.6 cm away: the tethers' first moment.
TEST(BeadChain, CentreOfMassIsTheContinuousTethersAtTheStation) {
  const Scenario sc = paper_with_beads(10, 10, 10);
  const BeadChain b = expand_beads(sc);
  const RadialEquilibrium nodes = solve_bead_chain_equilibrium(b);
  const RadialEquilibrium eq = collapse_beads(b, nodes);
  double moment = 0.0, mass = 0.0, massless_moment = 0.0;
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    moment += sc.bodies[i].mass_kg * eq.offsets_m[i];
    massless_moment += sc.bodies[i].mass_kg * eq.offsets_m[i];
    mass += sc.bodies[i].mass_kg;
  }
  for (std::size_t j = 0; j < sc.segments.size(); ++j) {
    moment += tether_mass_kg(sc.segments[j]) * 0.5 * (eq.offsets_m[j] + eq.offsets_m[j + 1]);
  }
  const double tethers_kg = tether_mass_kg(sc.segments[0]) + tether_mass_kg(sc.segments[1]) + tether_mass_kg(sc.segments[2]);
  EXPECT_NEAR(moment / (mass + tethers_kg), 0.0, 1e-4);
  EXPECT_NEAR(eq.offsets_m[reference_body_index(sc)], 0.0, 1e-6);
  EXPECT_GT(std::abs(massless_moment / mass), 0.05) << "the tethers' mass moves the CM by centimetres";
  // The lowest tether's links share its CM-placing length equally.
  for (std::size_t l = 1; l < b.link_count[0]; ++l) EXPECT_NEAR(nodes.deployed_length_m[l], nodes.deployed_length_m[0], 1e-9);
  // Collapsed lengths are the links' sums.
  double lower = 0.0;
  for (std::size_t l = 0; l < b.link_count[0]; ++l) lower += nodes.stretched_length_m[l];
  EXPECT_DOUBLE_EQ(eq.stretched_length_m[0], lower);
}

// The tension along a hanging tether with mass rises toward the Station: the top link of the
// lower tether holds up its platform and the whole tether against gravity minus centrifugal,
// per unit mass at depth d below the CM (to second order in d/R0, as in the Station's DC):
// 3 w^2 (d + d^2/R0 - I/(M R0)), the tether a uniform rod (mean d and mean d^2 over its
// length). Within 1e-4 (the next terms, (d/R0)^2 ~ 2e-6, and the lumping's 1/(4 (N+1)^2) of
// the tether's 0.5 % share of the load, 1e-5).
TEST(BeadChain, TensionCarriesTheTethersOwnWeight) {
  const Scenario sc = paper_with_beads(10, 0, 0);
  const BeadChain b = expand_beads(sc);
  const RadialEquilibrium nodes = solve_bead_chain_equilibrium(b);
  const double w2 = nodes.rate_rad_per_s * nodes.rate_rad_per_s;
  const double r0 = kEarthEquatorialRadius_m + sc.orbit.altitude_m;
  double inertia = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < b.chain.bodies.size(); ++i) {
    inertia += b.chain.bodies[i].mass_kg * nodes.offsets_m[i] * nodes.offsets_m[i];
    mass += b.chain.bodies[i].mass_kg;
  }
  auto pull = [&](double mean_d, double mean_d2) { return 3.0 * w2 * (mean_d + mean_d2 / r0 - inertia / (mass * r0)); };
  const double platform_d = -nodes.offsets_m[0], station_d = -nodes.offsets_m[b.body_node[1]];
  const double rod_d = 0.5 * (platform_d + station_d);
  const double rod_d2 = (platform_d * platform_d + platform_d * station_d + station_d * station_d) / 3.0;
  const double expected = 10e3 * pull(platform_d, platform_d * platform_d) + tether_mass_kg(sc.segments[0]) * pull(rod_d, rod_d2);
  EXPECT_NEAR(nodes.tension_N[b.sensed_link[0]], expected, 1e-4 * expected);
  EXPECT_GT(nodes.tension_N[b.sensed_link[0]], nodes.tension_N[0]) << "the bottom link carries only the platform";
}

}  // namespace
}  // namespace tecs::core
