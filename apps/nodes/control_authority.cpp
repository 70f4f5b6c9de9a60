#include "control_authority.hpp"

#include <algorithm>
#include "tecs/exec/log.hpp"

namespace tecs::nodes {

ControlAuthority::ControlAuthority(const dds::Domain& domain, std::int64_t period_ns, std::string active, std::vector<std::string> standbys)
    : writer_(domain),
      period_ns_(period_ns),
      requests_(domain, /*keep_all=*/true),
      active_(std::move(active)),
      standbys_(std::move(standbys)) {
  publish(0, "start", -1);
}

std::string ControlAuthority::failover_candidate(const std::vector<std::string>& answered) const {
  for (const auto& s : standbys_) {
    if (s != active_ && std::find(answered.begin(), answered.end(), s) != answered.end()) return s;
  }
  if (!standbys_.empty()) return {};
  for (const auto& s : answered) {
    if (s != active_) return s;
  }
  return {};
}

std::optional<std::string> ControlAuthority::due_at(std::int64_t k) {
  requests_.take([&](const tecs_msg_HandoverRequest& r) {
    pending_.push_back({r.to_source ? r.to_source : "", r.at_tick, r.request_id});
    exec::log::info("handover request {}: to {}{} (now at tick {})", r.request_id, pending_.back().to,
                    r.at_tick >= 0 ? " at tick " + std::to_string(r.at_tick) : std::string(" at once"), k);
  });
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->at_tick > k) continue;
    const Pending p = *it;
    pending_.erase(it);
    if (p.to.empty() || p.to == active_) return std::nullopt;
    previous_ = active_;
    active_ = p.to;
    awaiting_first_answer_ = true;  // announced when its first command is applied (answered())
    handovers_.push_back({k, previous_, active_, "requested", p.request_id});
    return active_;
  }
  return std::nullopt;
}

void ControlAuthority::change(std::int64_t k, const std::string& to, const std::string& reason) {
  if (to == active_) return;
  const std::int64_t request_id = awaiting_first_answer_ ? handovers_.back().request_id : -1;
  previous_ = active_;
  active_ = to;
  awaiting_first_answer_ = false;
  handovers_.push_back({k, previous_, active_, reason, reason == "reverted" ? request_id : -1});
  publish(k, reason, reason == "reverted" ? request_id : -1);
  exec::log::warn("tick {}: {}: {} -> {}", k, reason, previous_, active_);
}

void ControlAuthority::publish(std::int64_t k, const std::string& reason, std::int64_t request_id) {
  const tecs_msg_HandoverReason r = reason == "start"       ? tecs_msg_HANDOVER_START
                                    : reason == "requested" ? tecs_msg_HANDOVER_REQUESTED
                                    : reason == "reverted"  ? tecs_msg_HANDOVER_REVERTED
                                                            : tecs_msg_HANDOVER_FAILOVER;
  writer_.write({.stamp = {.tick = k, .time_ns = k * period_ns_},
                 .active_source = const_cast<char*>(active_.c_str()),
                 .previous_source = const_cast<char*>(previous_.c_str()),
                 .reason = r,
                 .request_id = request_id});
  writer_.flush();
}

nlohmann::json ControlAuthority::handovers_json() const {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& h : handovers_) {
    j.push_back({{"tick", h.tick}, {"from", h.from}, {"to", h.to}, {"reason", h.reason}});
    if (h.request_id >= 0) j.back()["request_id"] = h.request_id;
  }
  return j;
}

}  // namespace tecs::nodes
