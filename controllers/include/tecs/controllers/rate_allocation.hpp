#pragma once
// From the rate each segment's natural length should change at, to the rates of the
// actuators that can change it: the segment's own reel, and the crawler, which moves natural
// length from the segment above the elevator to the one below (crawler rate u adds +u to the
// segment below and -u to the one above). The crawler serves as the reel of an adjacent
// segment that has none (the Station–elevator segment of the paper's system); the reels then
// make up the rest. Rates are additive, so the reel controller and the crawler planner each
// allocate their own and the reel controller sums them.

#include <span>
#include <vector>

#include "tecs/controllers/chain_parameters.hpp"

namespace tecs::controllers {

struct ActuatorRates {
  std::vector<double> reel_rate_m_per_s;    //!< per segment, 0 where no reel [m/s]
  double crawler_rate_m_per_s = 0.0;        //!< [m/s]
  std::vector<double> unreachable_m_per_s;  //!< per segment: what no actuator could give [m/s]
};

//! Sizes `rates` for the chain (the one allocation; not real-time safe).
void size_rates(ActuatorRates& rates, const ChainParameters& chain);
//! Into `out`, sized by size_rates. Real-time safe.
void allocate_rates(std::span<const double> segment_rates_m_per_s, const ChainParameters& chain, ActuatorRates& out);
//! The same into a new ActuatorRates. Not real-time safe.
ActuatorRates allocate_rates(std::span<const double> segment_rates_m_per_s, const ChainParameters& chain);

//! Whether segment j's natural length can be driven (its own reel, or the crawler beside it).
bool segment_is_actuated(std::size_t segment, const ChainParameters& chain);

}  // namespace tecs::controllers
