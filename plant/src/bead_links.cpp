#include "tecs/plant/bead_links.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tecs/core/radial_equilibrium.hpp"

namespace tecs::plant {

LinkLengths::LinkLengths(const NaturalLengthSource& segments, const core::BeadChain& beads)
    : segments_(segments),
      link_segment_(beads.link_segment),
      segment_length_m_(beads.link_count.size()),
      segment_rate_m_per_s_(beads.link_count.size()) {
  for (std::size_t s : link_segment_) share_.push_back(1.0 / static_cast<double>(beads.link_count[s]));
}

void LinkLengths::lengths_at(double t_s, std::span<double> lengths_m, std::span<double> rates_m_per_s) const {
  segments_.lengths_at(t_s, segment_length_m_, segment_rate_m_per_s_);
  for (std::size_t l = 0; l < link_segment_.size(); ++l) {
    lengths_m[l] = segment_length_m_[link_segment_[l]] * share_[l];
    rates_m_per_s[l] = segment_rate_m_per_s_[link_segment_[l]] * share_[l];
  }
}

Measurements collapse_beads(const core::BeadChain& beads, const Measurements& nodes) {
  Measurements m = nodes;
  m.bodies.clear();
  m.geometry.lateral_in_plane_m.clear();
  m.geometry.lateral_out_of_plane_m.clear();
  for (std::size_t node : beads.body_node) {
    m.bodies.push_back(nodes.bodies[node]);
    m.geometry.lateral_in_plane_m.push_back(nodes.geometry.lateral_in_plane_m[node]);
    m.geometry.lateral_out_of_plane_m.push_back(nodes.geometry.lateral_out_of_plane_m[node]);
  }
  m.segments.assign(beads.first_link.size(), SegmentMeasurement{});
  for (std::size_t j = 0; j < m.segments.size(); ++j) {
    SegmentMeasurement& g = m.segments[j];
    const BodyMeasurement& lower = m.bodies[j];
    const BodyMeasurement& upper = m.bodies[j + 1];
    const Eigen::Vector3d d = upper.position_cmrf_m - lower.position_cmrf_m;
    g.length_m = d.norm();
    g.length_rate_m_per_s = d.dot(upper.velocity_cmrf_m_per_s - lower.velocity_cmrf_m_per_s) / g.length_m;
    const std::size_t first = beads.first_link[j], count = beads.link_count[j];
    for (std::size_t l = first; l < first + count; ++l) {
      g.deployed_length_m += nodes.segments[l].deployed_length_m;
      g.natural_length_m += nodes.segments[l].natural_length_m;
      g.reel_rate_m_per_s += nodes.segments[l].reel_rate_m_per_s;
      g.temperature_K += nodes.segments[l].temperature_K / static_cast<double>(count);
    }
    g.tension_N = nodes.segments[beads.sensed_link[j]].tension_N;
  }
  return m;
}

double highest_link_mode_rad_per_s(const core::Segment& s) {
  const double length_m = s.natural_length_m ? *s.natural_length_m : s.stretched_length_m.value_or(0.0);
  const double link_m = length_m / static_cast<double>(s.beads + 1);
  return 2.0 * std::sqrt(core::axial_stiffness(s.material) / s.material.linear_density_kg_per_m) / link_m;
}

double stable_omega_step(core::IntegratorSettings::Method method) {
  switch (method) {
    case core::IntegratorSettings::Method::rk4:
      return kRk4StableOmegaStep;
    case core::IntegratorSettings::Method::leapfrog:
      return kLeapfrogStableOmegaStep;
    default:
      return 0.0;
  }
}

void check_bead_step(const core::Scenario& sc) {
  const core::IntegratorSettings& integrator = sc.simulation.integrator;
  const double bound = stable_omega_step(integrator.method);
  if (bound == 0.0) return;
  for (const core::Segment& s : sc.segments) {
    if (s.beads == 0) continue;
    const double omega = highest_link_mode_rad_per_s(s);
    if (omega * integrator.step_s <= bound) continue;
    std::ostringstream os;
    os << "segment " << s.name << ": " << s.beads << " beads make links whose highest longitudinal mode is " << omega
       << " rad/s (2 sqrt(EA/mu) / link length); " << (integrator.method == core::IntegratorSettings::Method::rk4 ? "RK4" : "the leapfrog")
       << " is stable on it for simulation.integrator.step_s <= " << bound / omega << " s, the scenario has " << integrator.step_s << " s";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace tecs::plant
