#include "tecs/engine/control_authority.hpp"

#include <algorithm>

#include "tecs/exec/log.hpp"

namespace tecs::engine {

ControlAuthority::ControlAuthority(std::string active, std::vector<std::string> standbys, AuthorityAnnouncer* announcer)
    : announcer_(announcer), active_(std::move(active)), standbys_(std::move(standbys)) {
  announce(0, HandoverReason::start, -1);
}

// Only a declared standby: a source that merely answers (one started by hand for a later
// `tecs swap --to-source`, or anyone on the domain) is never given the actuators unasked.
std::string ControlAuthority::failover_candidate(const std::vector<std::string>& answered) const {
  for (const auto& s : standbys_) {
    if (s != active_ && std::find(answered.begin(), answered.end(), s) != answered.end()) return s;
  }
  return {};
}

bool ControlAuthority::named(const std::string& source) const {
  const auto is = [&](const std::string& s) { return s == source; };
  return is(active_) || std::any_of(standbys_.begin(), standbys_.end(), is) ||
         std::any_of(pending_.begin(), pending_.end(), [&](const Pending& p) { return is(p.to); }) ||
         std::any_of(handovers_.begin(), handovers_.end(), [&](const Handover& h) { return is(h.from) || is(h.to); });
}

std::optional<ControlAuthority::Takeover> ControlAuthority::on_lost(const std::vector<std::string>& answered) const {
  std::string to = failover_candidate(answered);
  if (to.empty()) return std::nullopt;
  return Takeover{std::move(to), HandoverReason::failover};
}

std::optional<ControlAuthority::Takeover> ControlAuthority::on_overdue(const std::vector<std::string>& answered) const {
  if (!awaiting_first_answer_ || std::find(answered.begin(), answered.end(), previous_) == answered.end()) return std::nullopt;
  return Takeover{previous_, HandoverReason::reverted};
}

void ControlAuthority::request(std::string to, std::int64_t at_tick, std::int64_t request_id) {
  if (request_id >= 0 && !requested_.insert(request_id).second) return;  // sent again (tecs swap resends until answered)
  pending_.push_back({std::move(to), at_tick, request_id});
}

std::optional<std::string> ControlAuthority::due_at(std::int64_t k) {
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->at_tick > k) continue;
    const Pending p = *it;
    pending_.erase(it);
    if (p.to.empty()) return std::nullopt;
    if (p.to == active_) {  // already applied: answered so (no handover), so that its sender need not wait
      if (p.request_id >= 0) announce(k, HandoverReason::requested, p.request_id);
      return std::nullopt;
    }
    previous_ = active_;
    active_ = p.to;
    awaiting_first_answer_ = true;  // announced when its first command is applied (answered())
    handovers_.push_back({k, previous_, active_, HandoverReason::requested, p.request_id});
    return active_;
  }
  return std::nullopt;
}

void ControlAuthority::change(std::int64_t k, const std::string& to, HandoverReason reason) {
  if (to == active_) return;
  const bool reverted = reason == HandoverReason::reverted;
  const std::int64_t request_id = reverted && awaiting_first_answer_ ? handovers_.back().request_id : -1;
  previous_ = active_;
  active_ = to;
  awaiting_first_answer_ = false;
  handovers_.push_back({k, previous_, active_, reason, request_id});
  announce(k, reason, request_id);
  exec::log::warn("tick {}: {}: {} -> {}", k, to_string(reason), previous_, active_);
}

void ControlAuthority::answered() {
  if (!awaiting_first_answer_) return;
  awaiting_first_answer_ = false;
  const Handover& h = handovers_.back();
  announce(h.tick, h.reason, h.request_id);
}

void ControlAuthority::announce(std::int64_t k, HandoverReason reason, std::int64_t request_id) {
  if (announcer_) announcer_->announce(k, active_, previous_, reason, request_id);
}

}  // namespace tecs::engine
