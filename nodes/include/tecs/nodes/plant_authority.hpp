#pragma once
// The plant node's side of the control authority: the one policy (engine::ControlAuthority:
// who is applied, and who takes over) wired to DDS. Handover requests come on
// tecs/HandoverRequest (from `tecs swap`), every change goes out on tecs/ControlAuthority
// (transient-local: who is in charge, from which tick, why). Not thread-safe: the plant's cycle
// calls it, one thread at a time.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tecs/dds/authority_codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/engine/control_authority.hpp"

namespace tecs::nodes {

class PlantAuthority final : public engine::AuthorityAnnouncer {
 public:
  //! active: the source applied from tick 0; standbys: the failover candidates, in order.
  PlantAuthority(const dds::Domain& domain, std::int64_t period_ns, std::string active, std::vector<std::string> standbys);

  //! The policy: active(), failover_candidate(), change(), answered(), handovers().
  engine::ControlAuthority& policy() { return policy_; }
  const engine::ControlAuthority& policy() const { return policy_; }
  //! Takes new handover requests; returns the source to apply from tick k on if one is due
  //! (engine::ControlAuthority::due_at). Call before tick k's sensors go out.
  std::optional<std::string> due_at(std::int64_t k);

  void announce(std::int64_t tick, const std::string& active, const std::string& previous, engine::HandoverReason reason,
                std::int64_t request_id) override;

 private:
  // The request reader first: an operator that sees the plant's ControlAuthority writer (tecs
  // swap) then finds this reader there too, and does not take another reader of requests (a
  // recorder's) for the plant's.
  dds::HandoverRequestReader requests_;
  dds::ControlAuthorityWriter writer_;
  engine::ControlAuthority policy_;  // last: it announces the start through writer_
};

}  // namespace tecs::nodes
