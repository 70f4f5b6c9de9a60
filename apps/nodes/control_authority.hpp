#pragma once
// Whose actuator commands the plant applies: one source at a time (the plant owns that
// choice), from a given tick on, changed only at tick boundaries and only by
//   - a handover request (tecs/HandoverRequest, from `tecs swap`): from its tick on, or from
//     the next tick the plant runs;
//   - a failover: the active source is gone (its writer no longer matched: deleted, or its
//     participant's lease ran out) or, in real time, silent for `failover_ticks` ticks while
//     another source answers: the first standby source that answers the tick takes over;
//   - a revert: a source handed over to that has not answered its first tick within the
//     handover timeout (lockstep) or `failover_ticks` ticks (real time), while the one before
//     it still answers: the previous one goes on, and that is said.
// Every change is published on tecs/ControlAuthority (transient-local: who is in charge, from
// which tick, why) and kept for the run's reports (`handovers` in rate_group.json, summary.json
// and launch.json). Not thread-safe: the plant's cycle calls it, one thread at a time.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::nodes {

struct Handover {
  std::int64_t tick = 0;  //!< the first tick applied from `to`
  std::string from, to;
  std::string reason;  //!< "requested", "failover", "reverted"
  std::int64_t request_id = -1;
};

class ControlAuthority {
 public:
  //! active: the source applied from tick 0; standbys: the failover candidates, in order
  //! (empty: any other source that answers).
  ControlAuthority(const dds::Domain& domain, std::int64_t period_ns, std::string active, std::vector<std::string> standbys);

  const std::string& active() const { return active_; }
  const std::string& previous() const { return previous_; }
  //! The failover candidates named at the start, in order.
  const std::vector<std::string>& standbys() const { return standbys_; }
  //! The source a failover from the active one goes to, among those that answered: the first
  //! standby named, else any other. Empty when none did.
  std::string failover_candidate(const std::vector<std::string>& answered) const;

  //! A handover asked for on the command line (tecs-plant --handover TICK:SOURCE): as a request.
  void schedule(std::int64_t tick, const std::string& to) { pending_.push_back({to, tick, -1}); }
  //! Takes new handover requests; returns the source to apply from tick k on if one is due
  //! (and records the handover). Call before tick k's sensors go out.
  std::optional<std::string> due_at(std::int64_t k);
  //! Changes the active source from tick k on for `reason` ("failover", "reverted").
  void change(std::int64_t k, const std::string& to, const std::string& reason);
  //! Whether the active source was handed over to and has not answered since.
  bool awaiting_first_answer() const { return awaiting_first_answer_; }
  //! The active source's command was applied: a handover to it is announced now (on
  //! tecs/ControlAuthority, which so names only sources whose commands are applied).
  void answered() {
    if (!awaiting_first_answer_) return;
    awaiting_first_answer_ = false;
    const Handover& h = handovers_.back();
    publish(h.tick, h.reason, h.request_id);
  }

  const std::vector<Handover>& handovers() const { return handovers_; }
  nlohmann::json handovers_json() const;

 private:
  void publish(std::int64_t k, const std::string& reason, std::int64_t request_id);

  dds::Writer<tecs_msg_ControlAuthority> writer_;
  std::int64_t period_ns_;
  dds::Reader<tecs_msg_HandoverRequest> requests_;
  std::string active_, previous_;
  std::vector<std::string> standbys_;
  struct Pending {
    std::string to;
    std::int64_t at_tick = -1;
    std::int64_t request_id = -1;
  };
  std::vector<Pending> pending_;
  std::vector<Handover> handovers_;
  bool awaiting_first_answer_ = false;
};

}  // namespace tecs::nodes
