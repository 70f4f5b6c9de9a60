#include "tecs/plant/plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tecs/core/constants.hpp"
#include "tecs/plant/aerodynamic_drag.hpp"
#include "tecs/plant/measure.hpp"
#include "tecs/plant/radiative_heating.hpp"

namespace tecs::plant {

namespace {
//! Drag on the bodies (environment.drag) and on the segments (environment.tether_drag).
std::unique_ptr<AerodynamicDrag> drag_force(const core::Scenario& sc, std::shared_ptr<const EnvironmentModel> env) {
  std::vector<BodyDragProperties> bodies;
  for (const auto& b : sc.bodies) bodies.push_back({sc.environment.drag ? b.drag_coefficient * b.frontal_area_m2 : 0.0, b.name, b.bead});
  std::vector<SegmentDragProperties> segments;
  if (sc.environment.tether_drag) {
    for (const auto& s : sc.segments) segments.push_back({sc.environment.tether_drag_coefficient * s.material.diameter_m});
  }
  return std::make_unique<AerodynamicDrag>(std::move(env), std::move(bodies), std::move(segments));
}

//! Eq. (2) for every segment, from its material (Table 1 for Kevlar).
std::unique_ptr<RadiativeHeating> segment_heating(const core::Scenario& sc, std::shared_ptr<const EnvironmentModel> env) {
  std::vector<WireThermalProperties> wires;
  for (const auto& s : sc.segments) {
    const core::TetherMaterial& m = s.material;
    wires.push_back({0.5 * m.diameter_m, m.solar_absorptivity, m.infrared_absorptivity, m.emissivity,
                     m.linear_density_kg_per_m * m.specific_heat_J_per_kgK});
  }
  return std::make_unique<RadiativeHeating>(std::move(env), std::move(wires));
}
//! The chain the plant integrates, after checking its links against the integrator's step.
core::BeadChain checked_bead_chain(const core::Scenario& sc) {
  check_bead_step(sc);
  return core::expand_beads(sc);
}
}  // namespace

std::unique_ptr<ChainModel> make_chain_model(const core::Scenario& sc, std::shared_ptr<const EnvironmentModel> env) {
  if (!env) env = std::make_shared<const EnvironmentModel>(sc);
  std::vector<ChainBody> bodies;
  for (const auto& b : sc.bodies) bodies.push_back({b.name, b.mass_kg});
  std::vector<ChainSegment> segments;
  for (const auto& s : sc.segments) {
    segments.push_back({s.name, axial_stiffness(s.material), s.material.thermal_expansion_per_K, s.material.reference_temperature_K,
                        s.kelvin_voigt_time_s});
  }
  auto model = std::make_unique<ChainModel>(std::move(bodies), std::move(segments), sc.environment.j2);
  if (sc.environment.drag || sc.environment.tether_drag) model->add_external_force(drag_force(sc, env));
  if (sc.environment.thermal) model->set_segment_heating(segment_heating(sc, env));
  return model;
}

Plant::Plant(const core::Scenario& scenario)
    : scenario_(scenario),
      beads_(checked_bead_chain(scenario)),
      timing_(core::control_timing(scenario.simulation)),
      initial_(make_initial_state(beads_)),
      environment_(std::make_shared<const EnvironmentModel>(scenario)),
      model_(make_chain_model(beads_.chain, environment_)),
      actuators_(std::make_unique<ActuatorSet>(scenario, initial_.equilibrium.deployed_length_m)),
      integrator_(make_integrator(scenario.simulation.integrator, model_->state_size())),
      state_(initial_.state),
      commands_(actuators_->zero_commands()),
      terminator_(scenario.environment.shadow_model) {
  if (beads_.has_beads) {
    link_lengths_ = std::make_unique<LinkLengths>(*actuators_, beads_);
    model_->set_natural_length_source(link_lengths_.get());
  } else {
    model_->set_natural_length_source(actuators_.get());
  }
  hold_environment();
  watch_terminator(0.0);
}

void Plant::hold_environment() {
  if (scenario_.environment.density_update == core::Environment::DensityUpdate::tick) model_->hold_environment(time_s(), state_);
}

void Plant::watch_terminator(double t_s) {
  const Eigen::Vector3d cm = center_of_mass_m(state_);
  if (cm.dot(environment_->sun(t_s).direction) >= 0.0)
    terminator_.advance_sunward(t_s);
  else
    terminator_.advance(t_s, environment_->shadow_margins(cm, t_s));
}

Eigen::Vector3d Plant::center_of_mass_m(const Eigen::VectorXd& x) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < model_->body_count(); ++i) {
    const double m = model_->bodies()[i].mass_kg;
    sum += m * model_->position(x, i);
    mass += m;
  }
  return sum / mass;
}

double Plant::time_s() const { return static_cast<double>(time_ns()) / static_cast<double>(core::kNanosecondsPerSecond); }

void Plant::set_state(const Eigen::VectorXd& state) {
  if (state.size() != state_.size()) throw std::invalid_argument("Plant::set_state: wrong state size");
  state_ = state;
  integrator_->reset();
  free_running_ = false;
  hold_environment();
  terminator_.start(time_s(), environment_->shadow_margins(center_of_mass_m(state_), time_s()));  // a new history
}

void Plant::check_finite(const Eigen::VectorXd& x) const {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw std::runtime_error("tick " + std::to_string(tick_) + ": the plant state is no longer finite (element " + std::to_string(i) +
                               "); the integrator step is too large for these dynamics");
    }
  }
}

void Plant::step() {
  if (free_running_) {  // back to tick by tick, from the state the free run left at this tick
    free_running_ = false;
    integrator_->reset();
  }
  const double t0 = time_s();
  const double t1 = static_cast<double>((tick_ + 1) * timing_.control_period_ns) / static_cast<double>(core::kNanosecondsPerSecond);
  actuators_->begin_tick(commands_, t0, t1 - t0, tick_);
  integrator_->advance(*model_, t0, t1, state_);
  actuators_->end_tick();
  ++tick_;
  check_finite(state_);
  hold_environment();  // the start of the next tick, and what measure() reads
  watch_terminator(t1);
}

FreeStepper& Plant::start_free_run() {
  FreeStepper* stepper = integrator_->free_stepper();
  if (!stepper) {
    throw std::logic_error("the " + integrator_->name() +
                           " integrator steps only tick by tick; stepping across ticks "
                           "needs simulation.integrator.method: dopri45");
  }
  if (scenario_.environment.density_update == core::Environment::DensityUpdate::tick &&
      (scenario_.environment.drag || scenario_.environment.tether_drag)) {
    throw std::logic_error(
        "stepping across ticks needs environment.density_update: evaluation (the density is held "
        "for one tick under `tick`)");
  }
  if (!actuators_->at_rest_under(commands_)) {
    throw std::logic_error("tick " + std::to_string(tick_) + ": the actuators move, so the plant cannot step across ticks");
  }
  stepper->start_free(*model_, time_s(), state_);
  free_running_ = true;
  watched_to_s_ = time_s();
  free_sample_.resize(state_.size());
  return *stepper;
}

void Plant::watch_terminator_free(const FreeStepper& stepper, double t_s) {
  stepper.interpolate(t_s, free_sample_);
  const Eigen::Vector3d cm = center_of_mass_m(free_sample_);
  if (cm.dot(environment_->sun(t_s).direction) >= 0.0) {
    terminator_.advance_sunward(t_s);
  } else {
    const ShadowMargins margins = environment_->shadow_margins(cm, t_s);
    auto margins_at = [&](double t) {  // free_sample_ is free again: cm is taken
      stepper.interpolate(t, free_sample_);
      return environment_->shadow_margins(center_of_mass_m(free_sample_), t);
    };
    terminator_.advance(t_s, margins, margins_at);
  }
  watched_to_s_ = t_s;
}

void Plant::run_free_to(std::int64_t tick) {
  if (tick <= tick_) return;
  FreeStepper& stepper = free_running_ ? *integrator_->free_stepper() : start_free_run();
  const double t_end = static_cast<double>(tick * timing_.control_period_ns) / static_cast<double>(core::kNanosecondsPerSecond);
  while (stepper.step_end_s() < t_end) {
    if (watched_to_s_ < stepper.step_end_s()) watch_terminator_free(stepper, stepper.step_end_s());
    stepper.free_step(*model_, kMaxFreeStep_s);
    check_finite(stepper.free_state());
  }
  watch_terminator_free(stepper, t_end);
  stepper.interpolate(t_end, state_);
  tick_ = tick;
}

Measurements Plant::measure() const {
  Measurements m = measure_chain(*model_, *actuators_, state_, time_s());
  if (beads_.has_beads) m = collapse_beads(beads_, m);
  m.tick = tick_;
  m.time_ns = time_ns();
  m.illumination_fraction = environment_->illumination(m.center_of_mass.position_m, time_s()).fraction;
  m.terminator_events = terminator_.events();
  return m;
}

}  // namespace tecs::plant
