#include "tecs/plant/chain_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "tecs/plant/gravity.hpp"
#include "tecs/plant/tether_tension.hpp"

namespace tecs::plant {

namespace {
void size_evaluation(ChainEvaluation& e, std::size_t bodies, std::size_t segments) {
  // Every vector is sized together: one check spares the resizes on each derivative.
  if (e.gravity_m_per_s2.size() == bodies && e.temperature_rate_K_per_s.size() == segments) return;
  e.gravity_m_per_s2.resize(bodies);
  e.nongravitational_force_N.resize(bodies);
  e.length_m.resize(segments);
  e.length_rate_m_per_s.resize(segments);
  e.deployed_length_m.resize(segments);
  e.deployed_rate_m_per_s.resize(segments);
  e.natural_length_m.resize(segments);
  e.tension_N.resize(segments);
  e.temperature_K.resize(segments);
  e.temperature_rate_K_per_s.resize(segments);
}
}  // namespace

ChainModel::ChainModel(std::vector<ChainBody> bodies, std::vector<ChainSegment> segments, bool with_j2)
    : bodies_(std::move(bodies)), segments_(std::move(segments)), with_j2_(with_j2) {
  if (bodies_.empty()) throw std::invalid_argument("ChainModel: needs at least one body");
  if (segments_.size() + 1 != bodies_.size()) {
    throw std::invalid_argument("ChainModel: a chain of N bodies has N-1 segments");
  }
  for (const auto& b : bodies_) {
    if (!(b.mass_kg > 0.0)) throw std::invalid_argument("ChainModel: body " + b.name + " needs a mass > 0 kg");
  }
  size_evaluation(scratch_, bodies_.size(), segments_.size());
  positions_scratch_.resize(bodies_.size());
  velocities_scratch_.resize(bodies_.size());
}

void ChainModel::add_external_force(std::unique_ptr<ExternalForce> force) { external_forces_.push_back(std::move(force)); }

void ChainModel::set_segment_heating(std::unique_ptr<SegmentHeating> heating) { heating_ = std::move(heating); }

Eigen::VectorXd ChainModel::make_state(std::span<const Eigen::Vector3d> positions_m, std::span<const Eigen::Vector3d> velocities_m_per_s,
                                       std::span<const double> temperatures_K) const {
  const std::size_t n = bodies_.size();
  if (positions_m.size() != n || velocities_m_per_s.size() != n || temperatures_K.size() != segments_.size()) {
    throw std::invalid_argument("ChainModel::make_state: one position and one velocity per body, one temperature per segment");
  }
  Eigen::VectorXd x(static_cast<Eigen::Index>(state_size()));
  for (std::size_t i = 0; i < n; ++i) {
    x.segment<3>(static_cast<Eigen::Index>(3 * i)) = positions_m[i];
    x.segment<3>(static_cast<Eigen::Index>(3 * (n + i))) = velocities_m_per_s[i];
  }
  for (std::size_t j = 0; j < segments_.size(); ++j) x[static_cast<Eigen::Index>(temperature_offset() + j)] = temperatures_K[j];
  return x;
}

void ChainModel::evaluate(double t_s, const Eigen::VectorXd& x, ChainEvaluation& out) const {
  const std::size_t n = bodies_.size();
  const std::size_t s = segments_.size();
  size_evaluation(out, n, s);
  load_bodies(x);
  for (std::size_t i = 0; i < n; ++i) {
    out.gravity_m_per_s2[i] = gravity_acceleration(positions_scratch_[i], with_j2_);
    out.nongravitational_force_N[i].setZero();
  }
  if (s > 0) {
    if (lengths_ == nullptr) throw std::logic_error("ChainModel: no natural-length source set");
    lengths_->lengths_at(t_s, out.deployed_length_m, out.deployed_rate_m_per_s);
  }
  for (std::size_t j = 0; j < s; ++j) {
    const ChainSegment& seg = segments_[j];
    out.temperature_K[j] = temperature(x, j);
    const double thermal_factor = 1.0 + seg.thermal_expansion_per_K * (out.temperature_K[j] - seg.reference_temperature_K);
    const double natural_m = out.deployed_length_m[j] * thermal_factor;
    const double natural_rate = out.deployed_rate_m_per_s[j] * thermal_factor;
    const Eigen::Vector3d d = positions_scratch_[j + 1] - positions_scratch_[j];
    const double length_m = d.norm();
    const Eigen::Vector3d u = d / length_m;
    const double length_rate = u.dot(velocities_scratch_[j + 1] - velocities_scratch_[j]);
    const double tension_N = tether_tension(length_m, length_rate, natural_m, natural_rate, seg.axial_stiffness_N, seg.kelvin_voigt_time_s);
    out.length_m[j] = length_m;
    out.length_rate_m_per_s[j] = length_rate;
    out.natural_length_m[j] = natural_m;
    out.tension_N[j] = tension_N;
    out.nongravitational_force_N[j] += tension_N * u;
    out.nongravitational_force_N[j + 1] -= tension_N * u;
  }
  if (!external_forces_.empty()) {
    const ForceContext context{t_s, positions_scratch_, velocities_scratch_};
    for (const auto& f : external_forces_) f->add_forces(context, out.nongravitational_force_N);
  }
  if (heating_ && s > 0) {
    const HeatingContext context{t_s, positions_scratch_, out.temperature_K};
    heating_->temperature_rates(context, out.temperature_rate_K_per_s);
  } else {
    std::fill(out.temperature_rate_K_per_s.begin(), out.temperature_rate_K_per_s.end(), 0.0);
  }
}

void ChainModel::load_bodies(const Eigen::VectorXd& x) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    positions_scratch_[i] = position(x, i);
    velocities_scratch_[i] = velocity(x, i);
  }
}

void ChainModel::hold_environment(double t_s, const Eigen::VectorXd& x) {
  if (external_forces_.empty()) return;
  load_bodies(x);
  const ForceContext context{t_s, positions_scratch_, velocities_scratch_};
  for (const auto& f : external_forces_) f->hold_environment(context);
}

void ChainModel::derivative(double t_s, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) const {
  evaluate(t_s, x, scratch_);
  const std::size_t n = bodies_.size();
  const auto velocity_offset = static_cast<Eigen::Index>(3 * n);
  dxdt.head(velocity_offset) = x.segment(velocity_offset, velocity_offset);
  for (std::size_t i = 0; i < n; ++i) {
    dxdt.segment<3>(velocity_offset + static_cast<Eigen::Index>(3 * i)) =
        scratch_.gravity_m_per_s2[i] + scratch_.nongravitational_force_N[i] / bodies_[i].mass_kg;
  }
  for (std::size_t j = 0; j < segments_.size(); ++j) {
    dxdt[static_cast<Eigen::Index>(temperature_offset() + j)] = scratch_.temperature_rate_K_per_s[j];
  }
}

}  // namespace tecs::plant
