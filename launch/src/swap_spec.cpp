#include "tecs/launch/swap_spec.hpp"

#include <algorithm>
#include <stdexcept>

#include "tecs/core/node_names.hpp"

namespace tecs::launch {

namespace {

std::int64_t swap_tick(const std::string& asked, std::size_t colon) {
  if (colon == std::string::npos) return -1;
  try {
    return std::stoll(asked.substr(0, colon));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

std::vector<Swap> parse_swaps(const std::vector<std::string>& asked, std::vector<std::string> sources) {
  std::vector<Swap> swaps;
  for (const auto& a : asked) {
    const auto colon = a.find(':');
    Swap s;
    s.tick = swap_tick(a, colon);
    if (s.tick < 0 || colon + 1 >= a.size()) throw std::invalid_argument("--swap " + a + ": expected TICK:CONTROLLER, e.g. 30000:passive");
    const std::string to = a.substr(colon + 1);
    if (std::find(sources.begin(), sources.end(), to) != sources.end()) {
      s.source = to;
    } else {
      s.implementation = to;
      s.source = core::names::swapped_in_source(to);
      if (std::find(sources.begin(), sources.end(), s.source) != sources.end()) {
        throw std::invalid_argument("--swap " + a + ": " + s.source + " is started twice");
      }
      sources.push_back(s.source);
    }
    swaps.push_back(s);
  }
  return swaps;
}

}  // namespace tecs::launch
