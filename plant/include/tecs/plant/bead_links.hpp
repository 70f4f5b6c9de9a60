#pragma once
// The plant's side of tethers with mass (core/bead_chain.hpp): the reels' and the crawler's
// natural lengths per scenario segment shared equally by the segment's links, and the
// measurements of the expanded chain (per node and link) read back per scenario body and
// segment, as the sensors see them.

#include <vector>

#include "tecs/core/scenario.hpp"

#include "tecs/core/bead_chain.hpp"
#include "tecs/plant/chain_model.hpp"
#include "tecs/plant/measurements.hpp"

namespace tecs::plant {

//! Natural lengths per link: its segment's l_0 (and rate) over the segment's link count.
class LinkLengths final : public NaturalLengthSource {
 public:
  LinkLengths(const NaturalLengthSource& segments, const core::BeadChain& beads);
  void lengths_at(double t_s, std::span<double> lengths_m, std::span<double> rates_m_per_s) const override;

 private:
  const NaturalLengthSource& segments_;
  std::vector<std::size_t> link_segment_;
  std::vector<double> share_;  //!< per link: 1 / its segment's link count
  mutable std::vector<double> segment_length_m_, segment_rate_m_per_s_;
};

//! Per scenario body: its node's; per scenario segment: the distance between its two bodies
//! and its rate, its links' summed natural lengths and rates, the tension of its sensed link
//! (bead_chain.hpp) and the mean of its links' temperatures; the lateral deflections of the
//! scenario's bodies.
Measurements collapse_beads(const core::BeadChain& beads, const Measurements& nodes);

//! Highest longitudinal mode of a beaded segment's links [rad/s]: 2 sqrt(k/m) for a link of
//! stiffness k = EA/dl between beads of mass m = mu dl, i.e. 2 sqrt(EA/mu) / dl.
double highest_link_mode_rad_per_s(const core::Segment& segment);
//! RK4 is stable on an oscillation while omega h <= 2.83; the plant asks omega h <= 2.5.
inline constexpr double kRk4StableOmegaStep = 2.5;
//! The leapfrog while omega h < 2; the plant asks omega h <= 1.8.
inline constexpr double kLeapfrogStableOmegaStep = 1.8;
//! The bound above for a fixed-step method (0 for one it does not check: dopri45 adapts, abm4).
double stable_omega_step(core::IntegratorSettings::Method method);
//! Throws std::invalid_argument, naming the segment, its mode and the largest step, when the
//! scenario's fixed RK4 or leapfrog step cannot integrate a beaded segment stably.
void check_bead_step(const core::Scenario& scenario);

}  // namespace tecs::plant
