#pragma once
// `--swap TICK:CONTROLLER`, one parser for `tecs run` and `tecs launch`: from tick TICK the
// plant applies another reel controller. CONTROLLER is a source already in the run (the first,
// its standby, one swapped in before: the actuators go back to it) or an implementation, started
// as source reel-controller-CONTROLLER and activated on tick TICK's frame.

#include <cstdint>
#include <string>
#include <vector>

namespace tecs::launch {

struct Swap {
  std::int64_t tick = 0;
  std::string source;          //!< the source applied from `tick` on
  std::string implementation;  //!< the reel controller to start as `source`; empty: a source already there
};

//! Parses every --swap in order. `sources`: those in the run before any swap (reel-controller,
//! and reel-controller-standby with a standby). Throws std::invalid_argument naming the option
//! for TICK:CONTROLLER malformed (a negative or missing tick, an empty name) or a source started twice.
std::vector<Swap> parse_swaps(const std::vector<std::string>& asked, std::vector<std::string> sources);

}  // namespace tecs::launch
