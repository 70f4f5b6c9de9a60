#include "tecs/plant/aerodynamic_drag.hpp"

#include <cmath>
#include <stdexcept>

#include "tecs/plant/earth_rotation.hpp"

namespace tecs::plant {

AerodynamicDrag::AerodynamicDrag(std::shared_ptr<const EnvironmentModel> environment, std::vector<BodyDragProperties> bodies,
                                 std::vector<SegmentDragProperties> segments)
    : environment_(std::move(environment)), bodies_(std::move(bodies)), segments_(std::move(segments)) {
  if (!environment_) throw std::invalid_argument("AerodynamicDrag: no environment");
  if (!segments_.empty() && segments_.size() + 1 != bodies_.size()) {
    throw std::invalid_argument("AerodynamicDrag: one segment entry between each pair of bodies, or none");
  }
  density_scratch_.resize(bodies_.size());
  flow_scratch_.resize(bodies_.size());
  bead_places_.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (!bodies_[i].bead) continue;
    std::size_t below = i, above = i;
    while (below > 0 && bodies_[below].bead) --below;
    while (above + 1 < bodies_.size() && bodies_[above].bead) ++above;
    if (bodies_[below].bead || bodies_[above].bead) throw std::invalid_argument("AerodynamicDrag: a bead outside its tether");
    bead_places_[i] = {below, above, static_cast<double>(i - below) / static_cast<double>(above - below)};
  }
}

void AerodynamicDrag::densities(const ForceContext& c, std::vector<double>& out) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (!bodies_[i].bead) out[i] = needs_density(i) ? density_at(i, c) : 0.0;
  }
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (!bodies_[i].bead) continue;
    const BeadPlace& p = bead_places_[i];
    const double a = out[p.below], b = out[p.above];
    out[i] = (a > 0.0 && b > 0.0) ? a * std::pow(b / a, p.fraction) : (1.0 - p.fraction) * a + p.fraction * b;
  }
}

double AerodynamicDrag::density_at(std::size_t body, const ForceContext& c) const {
  try {
    return environment_->air_density_kg_per_m3(c.positions_m[body], c.time_s);
  } catch (const std::domain_error& e) {
    throw std::domain_error("drag on body " + std::to_string(body) + (bodies_[body].name.empty() ? "" : " (" + bodies_[body].name + ")") +
                            " at t = " + std::to_string(c.time_s) + " s: " + e.what());
  }
}

bool AerodynamicDrag::needs_density(std::size_t i) const {
  const std::size_t n = bodies_.size();
  return bodies_[i].drag_area_m2 > 0.0 ||
         (!segments_.empty() && ((i > 0 && segments_[i - 1].drag_diameter_m > 0.0) || (i + 1 < n && segments_[i].drag_diameter_m > 0.0)));
}

void AerodynamicDrag::hold_environment(const ForceContext& c) {
  if (c.positions_m.size() != bodies_.size()) throw std::invalid_argument("AerodynamicDrag: wrong body count");
  next_density_.resize(bodies_.size());
  try {
    densities(c, next_density_);
  } catch (const std::domain_error&) {
    // A body below the model's floor: nothing is held from here on, so the evaluation that
    // needs that density (the next step's, or a measurement's) fails, naming the body, before
    // any state is built on it -- as without the hold.
    held_density_.clear();
    return;
  }
  held_density_.swap(next_density_);
}

void AerodynamicDrag::add_forces(const ForceContext& c, std::span<Eigen::Vector3d> forces_N) const {
  const std::size_t n = bodies_.size();
  if (c.positions_m.size() != n || forces_N.size() != n) throw std::invalid_argument("AerodynamicDrag: wrong body count");
  if (held_density_.empty()) densities(c, density_scratch_);
  for (std::size_t i = 0; i < n; ++i) {
    if (!held_density_.empty()) density_scratch_[i] = held_density_[i];
    flow_scratch_[i] = c.velocities_m_per_s[i] - corotating_air_velocity(c.positions_m[i]);
    const double q = 0.5 * density_scratch_[i] * bodies_[i].drag_area_m2;
    if (q > 0.0) forces_N[i] -= q * flow_scratch_[i].norm() * flow_scratch_[i];
  }
  for (std::size_t j = 0; j < segments_.size(); ++j) {
    const double cd_d = segments_[j].drag_diameter_m;
    if (!(cd_d > 0.0)) continue;
    const Eigen::Vector3d d = c.positions_m[j + 1] - c.positions_m[j];
    const double length_m = d.norm();
    const Eigen::Vector3d u = d / length_m;
    for (const std::size_t e : {j, j + 1}) {
      const Eigen::Vector3d across = flow_scratch_[e] - flow_scratch_[e].dot(u) * u;
      forces_N[e] -= (0.5 * length_m) * 0.5 * density_scratch_[e] * cd_d * across.norm() * across;
    }
  }
}

}  // namespace tecs::plant
