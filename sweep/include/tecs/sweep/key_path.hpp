#pragma once
// A scenario key as a sweep names it: map keys joined by dots, a list element by its index or
// by its `name`:
//
//     maneuver.alpha_per_s    simulation.control_rate_Hz    bodies[2].mass_kg
//     bodies[elevator].crawler.max_speed_m_s                 segments[lower_tether].reel.max_rate_m_s

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tecs::sweep {

struct KeyStep {
  std::string name;                    //!< the map key
  std::optional<std::size_t> index;    //!< [2]: the list element at this index
  std::optional<std::string> element;  //!< [elevator]: the list element whose name is this
};

//! Parses a key path. Throws std::invalid_argument saying what is wrong and where in the key.
std::vector<KeyStep> parse_key_path(const std::string& key);

}  // namespace tecs::sweep
