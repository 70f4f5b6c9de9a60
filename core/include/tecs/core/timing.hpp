#pragma once
// The control timing of a scenario, in integer nanoseconds, computed once here for every node
// (plant, reel controller, crawler planner, tools): tick k starts at k * control_period_ns.
// The control period, the output interval and the duration must each be a whole number of ns,
// and the last two whole numbers of ticks; anything else is refused, naming the key.

#include <cstdint>

#include "tecs/core/scenario.hpp"

namespace tecs::core {

struct Timing {
  std::int64_t control_period_ns = 0;  //!< [ns]
  std::int64_t output_period_ns = 0;   //!< [ns]
  std::int64_t duration_ns = 0;        //!< [ns]
  std::int64_t ticks = 0;              //!< duration / control period
  std::int64_t ticks_per_output = 0;
};

//! Throws std::invalid_argument naming the simulation key that does not fit.
Timing control_timing(const SimulationSettings& settings);

}  // namespace tecs::core
