#include "tecs/nodes/plant_authority.hpp"

#include "tecs/exec/log.hpp"

namespace tecs::nodes {

PlantAuthority::PlantAuthority(const dds::Domain& domain, std::int64_t period_ns, std::string active, std::vector<std::string> standbys)
    : requests_(domain), writer_(domain, period_ns), policy_(std::move(active), std::move(standbys), this) {}

std::optional<std::string> PlantAuthority::due_at(std::int64_t k) {
  requests_.take([&](const dds::HandoverRequestSample& r) {
    policy_.request(r.to_source, r.at_tick, r.request_id);
    exec::log::info("handover request {}: to {}{} (now at tick {})", r.request_id, r.to_source,
                    r.at_tick >= 0 ? " at tick " + std::to_string(r.at_tick) : std::string(" at once"), k);
  });
  return policy_.due_at(k);
}

void PlantAuthority::announce(std::int64_t tick, const std::string& active, const std::string& previous, engine::HandoverReason reason,
                              std::int64_t request_id) {
  writer_.write(tick, active, previous, reason, request_id);
}

}  // namespace tecs::nodes
