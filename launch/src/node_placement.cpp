#include "tecs/launch/node_placement.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>

#include "tecs/core/node_names.hpp"

namespace tecs::launch {

namespace {
namespace names = core::names;
const std::vector<std::string_view> kPlacedNodes = {names::kPlant, names::kReelController, names::kCrawler, names::kRecorder};
}  // namespace

std::map<std::string, std::string> node_placement(bool pin, const std::vector<std::string>& cpu_options,
                                                  const std::vector<int>& available) {
  std::map<std::string, std::string> placement;
  if (pin && !available.empty()) {
    const std::string last = std::to_string(available.back());
    const std::string before = std::to_string(available.size() >= 2 ? available[available.size() - 2] : available.back());
    placement = {{std::string(names::kPlant), last},
                 {std::string(names::kRecorder), last},
                 {std::string(names::kCrawler), before},
                 {std::string(names::kReelController), before}};
  }
  for (const auto& entry : cpu_options) {
    const auto eq = entry.find('=');
    const std::string node = entry.substr(0, eq);
    const std::string list = eq == std::string::npos ? "" : entry.substr(eq + 1);
    if (std::find(kPlacedNodes.begin(), kPlacedNodes.end(), node) == kPlacedNodes.end()) {
      throw std::runtime_error("--cpu " + entry + ": no such node (nodes: plant, reel-controller, crawler, recorder)");
    }
    bool well_formed = !list.empty() && list.front() != ',' && list.back() != ',' && list.find(",,") == std::string::npos &&
                       list.find_first_not_of("0123456789,") == std::string::npos;
    if (!well_formed) throw std::runtime_error("--cpu " + entry + ": expected NODE=CPUS, CPUS like 1 or 0,1");
    placement[node] = list;
  }
  return placement;
}

bool runs_in_background(bool pin, const std::string& node) { return pin && node == names::kCrawler; }

}  // namespace tecs::launch
