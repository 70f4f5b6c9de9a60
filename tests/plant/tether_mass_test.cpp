// Tethers with mass (core/bead_chain.hpp) in the plant: the longitudinal wave speed and the
// transverse string modes of a taut beaded tether in orbit against their closed forms, and the
// Station's longitudinal DC converging as the beads grow in number.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tecs/core/bead_chain.hpp"
#include "tecs/core/radial_equilibrium.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/plant/aerodynamic_drag.hpp"
#include "tecs/plant/plant.hpp"
#include "test_systems.hpp"
#include "tree_paths.hpp"

namespace tecs::plant {
namespace {

constexpr double kLength_m = 10000.0;
constexpr std::size_t kBeads = 40;

// A 10 km Kevlar tether (Table 1: EA = 6.16e4 N, mu = 4.85e-3 kg/m) with 40 beads between the
// Station (306 t) and a 10 t platform above it, on the local vertical; gravity only.
core::Scenario taut_tether(double duration_s, core::IntegratorSettings::Method method = core::IntegratorSettings::Method::rk4) {
  core::Scenario sc = testing::dumbbell(306e3, 10e3, kLength_m, duration_s, 50.0, 0.02);
  sc.segments[0].beads = kBeads;
  sc.environment.j2 = false;
  sc.simulation.integrator.method = method;
  return sc;
}

class TetherModes : public ::testing::TestWithParam<core::IntegratorSettings::Method> {};

//! Adds `shape(s) * direction * speed` to every bead's velocity, s = k/(N+1) its place along
//! the tether (0 at the lower body, 1 at the upper).
void kick_beads(Plant& plant, const Eigen::Vector3d& direction, double speed_m_per_s, const std::function<double(double)>& shape) {
  Eigen::VectorXd x = plant.state();
  const std::size_t nodes = plant.model().body_count();
  for (std::size_t k = 1; k + 1 < nodes; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(nodes - 1);
    x.segment<3>(static_cast<Eigen::Index>(3 * (nodes + k))) += speed_m_per_s * shape(s) * direction;
  }
  plant.set_state(x);
}

//! Unit vectors now: along the chain (bottom to top; it turns with the orbit) and normal to
//! the orbit plane (fixed without J2).
Eigen::Vector3d along_chain(const Plant& p) {
  const std::size_t last = p.model().body_count() - 1;
  return (p.model().position(p.state(), last) - p.model().position(p.state(), 0)).normalized();
}
Eigen::Vector3d orbit_normal(const Plant& p) {
  const Eigen::Vector3d r = p.model().position(p.state(), 0), v = p.model().velocity(p.state(), 0);
  return r.cross(v).normalized();
}

//! The middle bead's offset from the midpoint of the chord between the end bodies, along
//! `direction(plant)` [m].
using Direction = Eigen::Vector3d (*)(const Plant&);
double middle_bead_offset_m(const Plant& plant, Direction direction) {
  const std::size_t nodes = plant.model().body_count();
  const Eigen::VectorXd& x = plant.state();
  const Eigen::Vector3d mid = plant.model().position(x, nodes / 2);
  const Eigen::Vector3d chord = 0.5 * (plant.model().position(x, 0) + plant.model().position(x, nodes - 1));
  return (mid - chord).dot(direction(plant));
}

//! Angular frequency of the middle bead's offset along `direction` over the run [rad/s].
double middle_bead_frequency(Plant& plant, Direction direction) {
  testing::UpwardZeroCrossings crossings;
  const double rest_m = middle_bead_offset_m(plant, direction);
  testing::run_plant(plant, [&](const Plant& p) { crossings.add(p.time_s(), middle_bead_offset_m(p, direction) - rest_m); });
  EXPECT_GE(crossings.times().size(), 4u);
  return crossings.times().size() >= 2 ? crossings.angular_frequency() : 0.0;
}

// Longitudinal waves travel at c = sqrt(EA/mu) per unit natural length (mu u_tt = EA u_ss in
// the material coordinate s), so the first rod mode of a tether between two bodies much
// heavier than it (48.5 kg against 10 t and 306 t: the ends barely move) is f = c/(2 l_0):
// 3563 m/s over 20 km, 0.178 Hz. The 40 beads lower it by the discrete string's factor
// sin(pi/(2(N+1)))/(pi/(2(N+1))) = 1 - 2.4e-4, the end masses' give raises it by
// ~(m_tether/m_end)/pi^2 = 5e-5: measured within 1 % (the tolerance; both are far
// below it, and the zero crossings over 5 periods resolve the frequency to ~1e-3).
TEST_P(TetherModes, LongitudinalWavesTravelAtTheRodSpeed) {
  core::Scenario sc = taut_tether(28.0, GetParam());
  Plant plant(sc);
  kick_beads(plant, along_chain(plant), 1e-3, [](double s) { return std::sin(core::kPi * s); });
  const core::TetherMaterial& m = sc.segments[0].material;
  const double c = std::sqrt(core::axial_stiffness(m) / m.linear_density_kg_per_m);
  const double expected = core::kPi * c / kLength_m;  // 2 pi c / (2 l_0)
  const double measured = middle_bead_frequency(plant, along_chain);
  RecordProperty("measured_rad_per_s", std::to_string(measured));
  RecordProperty("expected_rad_per_s", std::to_string(expected));
  EXPECT_NEAR(measured, expected, 0.01 * expected);
}

// The first transverse (out-of-plane) string mode of the taut tether in orbit. A string of
// tension T, natural length l_0 stretched to L, mass mu per natural length: transverse waves
// travel at sqrt(T / (mu l_0 / L)) over L, so omega_1 = pi sqrt(T / (mu l_0 L)); the orbit adds
// the out-of-plane restoring term Omega^2 (omega^2 = omega_1^2 + Omega^2, 1.5e-4 here), and
// the beads the discrete factor (1 - 2.4e-4). T is not uniform: along the tether the gravity
// gradient on its own mass adds 3 Omega^2 mu s ds, 0.9 N on ~380 N; the first mode weighs the
// tension by cos^2(pi s/L), whose mean is within 0.1 % of the links' plain mean, used here.
// Within 1 %.
TEST_P(TetherModes, FirstStringModeOfATautTetherInOrbit) {
  core::Scenario sc = taut_tether(400.0, GetParam());
  Plant plant(sc);
  const core::BeadChain beads = core::expand_beads(sc);
  const core::RadialEquilibrium links = core::solve_bead_chain_equilibrium(beads);
  double tension_N = 0.0, stretched_m = 0.0;
  for (std::size_t l = 0; l < links.tension_N.size(); ++l) {
    tension_N += links.tension_N[l] / static_cast<double>(links.tension_N.size());
    stretched_m += links.stretched_length_m[l];
  }
  kick_beads(plant, orbit_normal(plant), 1e-3, [](double s) { return std::sin(core::kPi * s); });
  const double mu = sc.segments[0].material.linear_density_kg_per_m;
  const double discrete = std::sin(core::kPi / (2.0 * (kBeads + 1))) / (core::kPi / (2.0 * (kBeads + 1)));
  const double string = core::kPi * std::sqrt(tension_N / (mu * kLength_m * stretched_m)) * discrete;
  const double expected = std::sqrt(string * string + links.rate_rad_per_s * links.rate_rad_per_s);
  const double measured = middle_bead_frequency(plant, orbit_normal);
  RecordProperty("measured_rad_per_s", std::to_string(measured));
  RecordProperty("expected_rad_per_s", std::to_string(expected));
  RecordProperty("mean_tension_N", std::to_string(tension_N));
  EXPECT_NEAR(measured, expected, 0.01 * expected);
}

// Both fixed-step methods the plant checks the links against (RK4 at omega h = 0.64 here, the
// leapfrog at the same step: second order, its phase error (omega h)^2/24 = 2e-2 of a period
// on the 40 beads' highest mode and 5e-6 on these).
std::string method_name(const ::testing::TestParamInfo<core::IntegratorSettings::Method>& method) {
  return method.param == core::IntegratorSettings::Method::rk4 ? "rk4" : "leapfrog";
}
INSTANTIATE_TEST_SUITE_P(Integrators, TetherModes,
                         ::testing::Values(core::IntegratorSettings::Method::rk4, core::IntegratorSettings::Method::leapfrog), method_name);

// A fixed step too long for the links is refused before anything runs, naming the segment,
// its highest mode and the longest step: 10 beads on the 1 km upper_inner, 78.4 rad/s, need
// RK4 at <= 2.5/78.4 = 0.0319 s and the leapfrog at <= 1.8/78.4 = 0.0230 s.
TEST(TetherMass, AStepTooLongForTheLinksIsRefused) {
  core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
  for (auto& s : sc.segments) s.beads = 10;
  auto refusal = [&](core::IntegratorSettings::Method method, double step_s) {
    sc.simulation.integrator.method = method;
    sc.simulation.integrator.step_s = step_s;
    try {
      Plant plant(sc);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string rk4 = refusal(core::IntegratorSettings::Method::rk4, 0.05);
  EXPECT_NE(rk4.find("segment upper_inner"), std::string::npos) << rk4;
  EXPECT_NE(rk4.find("step_s <= 0.0318"), std::string::npos) << rk4;
  EXPECT_EQ(refusal(core::IntegratorSettings::Method::rk4, 0.025), "");
  const std::string leapfrog = refusal(core::IntegratorSettings::Method::leapfrog, 0.025);
  EXPECT_NE(leapfrog.find("the leapfrog is stable on it for simulation.integrator.step_s <= 0.0229"), std::string::npos) << leapfrog;
  EXPECT_EQ(refusal(core::IntegratorSettings::Method::leapfrog, 0.02), "");
}

// The Station's longitudinal DC at rest, CM at the Station, as the beads grow in number,
// against the closed form of the radial equilibrium with continuous tethers. With heights x_i
// above the CM (sum m_i x_i = 0) and eps = x/R0, gravity minus centrifugal at the Station,
// expanded to third order in eps (w^2/Omega^2 = 1 + 3 sum m eps^2/M - 4 sum m eps^3/M):
//
//   |a_station| = 3 Omega^2 (x_s + I/(M R0) - 4 K/(3 M R0^2)),  I = sum m x^2,  K = sum m x^3
//
// (the K term is 1.5e-4 of the DC on the paper's chain, whose lower platform hangs 0.5 km
// further down than the upper one rises; the next terms are ~1e-7). Each tether a uniform rod
// of mass mu l_0 between its bodies at heights a, b: I += m (a^2 + ab + b^2)/3,
// K += m (a + b)(a^2 + b^2)/4. The lumped beads' moments err from the rod's by ~1/(4 (N+1)^2)
// of the tethers' own share (0.17 % of I): 5e-5 of the DC at N = 2, 3e-6 at N = 10. Checked:
// the massless chain within 1e-5 of the closed form without tethers; with beads, within 1e-4
// at N = 2, 5 and 10, each nearer than the one before, and 1e-3 away from the massless DC
// (the tethers' inertia). Measured: 4e-6 massless; 8.4e-5, 2.4e-5, 1.0e-5 with 2, 5, 10 beads.
TEST(TetherMass, StationDcConvergesWithTheBeads) {
  auto station_dc = [](std::size_t beads, double* closed_form) {
    core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
    for (auto& s : sc.segments) s.beads = beads;
    sc.environment = core::Environment{};
    sc.environment.j2 = false;
    sc.simulation.integrator.step_s = 0.01;
    Plant plant(sc);
    const Measurements m = plant.measure();
    const std::size_t station = core::reference_body_index(sc);
    if (closed_form) {
      const double r0 = core::kEarthEquatorialRadius_m + sc.orbit.altitude_m;
      double inertia = 0.0, third = 0.0, mass = 0.0;
      auto z = [&](std::size_t i) { return -m.bodies[i].position_cmrf_m.z(); };
      for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
        inertia += sc.bodies[i].mass_kg * z(i) * z(i);
        third += sc.bodies[i].mass_kg * z(i) * z(i) * z(i);
        mass += sc.bodies[i].mass_kg;
      }
      for (std::size_t j = 0; j < sc.segments.size(); ++j) {
        const double mt = beads > 0 ? core::tether_mass_kg(sc.segments[j]) : 0.0;
        const double a = z(j), b = z(j + 1);
        inertia += mt * (a * a + a * b + b * b) / 3.0;
        third += mt * (a + b) * (a * a + b * b) / 4.0;
        mass += mt;
      }
      const double omega2 = core::kEarthMu_m3_per_s2 / (r0 * r0 * r0);
      *closed_form = 3.0 * omega2 * (z(station) + inertia / (mass * r0) - 4.0 * third / (3.0 * mass * r0 * r0));
    }
    return m.bodies[station].specific_force_sbrf_m_per_s2.z();
  };
  double massless_closed = 0.0;
  const double massless = station_dc(0, &massless_closed);
  double previous_error = INFINITY;
  for (std::size_t n : {2u, 5u, 10u}) {
    double closed = 0.0;
    const double dc = station_dc(n, &closed);
    const double error = std::abs(dc / closed - 1.0);
    RecordProperty("relative_error_N" + std::to_string(n), std::to_string(error));
    EXPECT_LT(error, 1e-4) << n << " beads: " << dc << " against " << closed;
    EXPECT_LT(error, previous_error) << n << " beads";
    EXPECT_GT(std::abs(dc / massless - 1.0), 1e-3) << "the tethers' mass shows in the DC";
    previous_error = error;
  }
  RecordProperty("relative_error_massless", std::to_string(std::abs(massless / massless_closed - 1.0)));
  EXPECT_LT(std::abs(massless / massless_closed - 1.0), 1e-5);
}

// Tether drag acts on every bead where it is on: the sum of the non-gravitational forces over
// the nodes (the tensions cancel) is the whole drag, bodies' and wires'. The wire's cross-flow
// drag is an integral over the tether's length of a density falling ~e-fold in 60 km; the
// massless segment takes it by the trapezoidal rule over 10 km (each end half the load,
// relative error ~(L/H)^2/12 ~ 2e-3), the beads by the same rule over their links. So 10 and
// 20 beads agree to 1e-4 of the wires' drag and the massless segment to 1 % of it (measured
// 2.671e-3 N with 10 and 20 beads, 2.678e-3 N massless).
TEST(TetherMass, TetherDragOnEveryBead) {
  auto wire_drag_N = [](std::size_t beads) {
    core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
    for (auto& s : sc.segments) s.beads = beads;
    sc.simulation.integrator.step_s = 0.01;
    sc.environment.density_update = core::Environment::DensityUpdate::evaluation;
    Eigen::Vector3d with_wires = Eigen::Vector3d::Zero(), bodies_only = Eigen::Vector3d::Zero();
    for (bool wires : {true, false}) {
      sc.environment.tether_drag = wires;
      Plant plant(sc);
      ChainEvaluation ev;
      plant.model().evaluate(0.0, plant.state(), ev);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto& f : ev.nongravitational_force_N) sum += f;
      (wires ? with_wires : bodies_only) = sum;
    }
    return (with_wires - bodies_only).norm();
  };
  const double massless = wire_drag_N(0), ten = wire_drag_N(10), twenty = wire_drag_N(20);
  RecordProperty("wire_drag_massless_N", std::to_string(massless));
  RecordProperty("wire_drag_10_beads_N", std::to_string(ten));
  RecordProperty("wire_drag_20_beads_N", std::to_string(twenty));
  EXPECT_GT(ten, 0.0);
  EXPECT_NEAR(ten, twenty, 1e-4 * twenty);
  EXPECT_NEAR(massless, twenty, 1e-2 * twenty);
}

// The beads' densities, log-linear between their tether's end bodies (aerodynamic_drag.hpp),
// against Jacchia-Roberts evaluated at every bead: on the shipped chain with 10 beads per
// segment, at its first state, the wires' drag (the whole drag less the bodies') agrees to
// 1e-3 (the log-density's bend over 10 km, estimated ~5e-4; measured 1.1e-4). The wires'
// drag there is 5.0e-4 N at the shipped solar minimum (0.5 rho v^2 C_d d over 20.5 km of wire,
// rho ~ 2e-13 kg/m^3 there); the first check keeps it from being trivially small.
TEST(TetherMass, BeadDensitiesBetweenTheBodiesMatchTheAtmosphere) {
  core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
  for (auto& s : sc.segments) s.beads = 10;
  sc.simulation.integrator.step_s = 0.025;
  const Plant plant(sc);
  const core::Scenario& chain = plant.beads().chain;
  auto environment = std::make_shared<const EnvironmentModel>(sc);
  std::vector<Eigen::Vector3d> r, v;
  for (std::size_t i = 0; i < plant.model().body_count(); ++i) {
    r.push_back(plant.model().position(plant.state(), i));
    v.push_back(plant.model().velocity(plant.state(), i));
  }
  const ForceContext context{0.0, r, v};
  auto wire_drag_N = [&](bool interpolate, bool wires) {
    std::vector<BodyDragProperties> bodies;
    for (const auto& b : chain.bodies) bodies.push_back({b.drag_coefficient * b.frontal_area_m2, b.name, interpolate && b.bead});
    std::vector<SegmentDragProperties> segments;
    if (wires) {
      for (const auto& s : chain.segments) segments.push_back({sc.environment.tether_drag_coefficient * s.material.diameter_m});
    }
    const AerodynamicDrag drag(environment, bodies, segments);
    std::vector<Eigen::Vector3d> forces(r.size(), Eigen::Vector3d::Zero());
    drag.add_forces(context, forces);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& f : forces) sum += f;
    return sum;
  };
  const double interpolated = (wire_drag_N(true, true) - wire_drag_N(true, false)).norm();
  const double evaluated = (wire_drag_N(false, true) - wire_drag_N(false, false)).norm();
  RecordProperty("relative", std::to_string(std::abs(interpolated / evaluated - 1.0)));
  EXPECT_GT(evaluated, 1e-4);
  EXPECT_NEAR(interpolated, evaluated, 1e-3 * evaluated);
}

// The leapfrog against RK4 on the shipped station keeping with 10 beads per segment and every
// model on, 2000 s of the plant alone: the means of the Station's and the elevator's
// longitudinal readings (what the report's DCs are) agree to 1e-5 of the Station's DC and 1e-7
// of the elevator's (measured over an orbit: 1.4e-6 and 1.3e-8). Sample by sample they differ
// by up to ~1e-8 g on the elevator: the links' highest modes (up to 12 Hz), which RK4 at
// omega h ~ 2 damps numerically and the leapfrog, symplectic, keeps; averaged over 300 s the
// difference is below 1e-9 g.
TEST(TetherMass, LeapfrogAgreesWithRk4OnTheDcs) {
  auto means = [](core::IntegratorSettings::Method method, double step_s) {
    core::Scenario sc = core::load_scenario(tecs::testing::source_dir().string() + "/scenarios/station_keeping.yaml");
    for (auto& s : sc.segments) s.beads = 10;
    sc.environment.tether_drag = true;
    sc.simulation.duration_s = 2000.0;
    sc.simulation.integrator.method = method;
    sc.simulation.integrator.step_s = step_s;
    Plant plant(sc);
    const std::size_t station = core::reference_body_index(sc);
    double st = 0.0, el = 0.0;
    int samples = 0;
    testing::run_plant(plant, [&](const Plant& p) {
      if (p.tick() % p.timing().ticks_per_output != 0) return;
      const Measurements m = p.measure();
      st += m.bodies[station].specific_force_sbrf_m_per_s2.z();
      el += m.bodies[station + 1].specific_force_sbrf_m_per_s2.z();
      ++samples;
    });
    return std::pair{st / samples, el / samples};
  };
  const auto [rk4_station, rk4_elevator] = means(core::IntegratorSettings::Method::rk4, 0.025);
  const auto [lf_station, lf_elevator] = means(core::IntegratorSettings::Method::leapfrog, 0.02);
  RecordProperty("station_relative", std::to_string(std::abs(lf_station / rk4_station - 1.0)));
  RecordProperty("elevator_relative", std::to_string(std::abs(lf_elevator / rk4_elevator - 1.0)));
  EXPECT_NEAR(lf_station, rk4_station, 1e-5 * std::abs(rk4_station));
  EXPECT_NEAR(lf_elevator, rk4_elevator, 1e-7 * std::abs(rk4_elevator));
}

}  // namespace
}  // namespace tecs::plant
