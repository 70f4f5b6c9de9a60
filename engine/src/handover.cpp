#include "tecs/engine/handover.hpp"

namespace tecs::engine {

nlohmann::json handovers_json(const std::vector<Handover>& handovers) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& h : handovers) {
    j.push_back({{"tick", h.tick}, {"from", h.from}, {"to", h.to}, {"reason", std::string(to_string(h.reason))}});
    if (h.request_id >= 0) j.back()["request_id"] = h.request_id;
  }
  return j;
}

}  // namespace tecs::engine
