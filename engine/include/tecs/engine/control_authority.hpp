#pragma once
// Whose actuator commands the plant applies: one source at a time, from a given tick on,
// changed only at tick boundaries and only by
//   - a handover request (tecs swap, --swap): from its tick on, or from the next tick run;
//   - a failover: the active source is lost (the transport says how: its writer gone, or in
//     real time silent for some ticks) while a declared standby answers: the first of them;
//   - a revert: a source handed over to that has not answered its first tick in time, while
//     the one before it still answers: the previous one goes on.
// The one policy of the in-process loop (tecs run) and of the plant node; the transport decides
// when a source counts as lost or late, this decides who takes over. Every change is announced
// (the plant node: on tecs/ControlAuthority) and kept for the run's reports. A source nobody
// named (not the launched one, not a standby, not asked for) is never applied.
// Not thread-safe: the tick's owner calls it, one thread at a time. Real-time safe but for
// request() and a change (each keeps a record).

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tecs/engine/handover.hpp"

namespace tecs::engine {

//! Told of every change of the applied source (the plant node publishes it).
class AuthorityAnnouncer {
 public:
  virtual ~AuthorityAnnouncer() = default;
  virtual void announce(std::int64_t tick, const std::string& active, const std::string& previous, HandoverReason reason,
                        std::int64_t request_id) = 0;
};

class ControlAuthority {
 public:
  //! active: the source applied from tick 0 (announced now); standbys: the failover candidates,
  //! in order (empty: no failover). announcer may be null.
  ControlAuthority(std::string active, std::vector<std::string> standbys, AuthorityAnnouncer* announcer = nullptr);

  const std::string& active() const { return active_; }
  const std::string& previous() const { return previous_; }
  const std::vector<std::string>& standbys() const { return standbys_; }
  //! The source a failover from the active one goes to, among those that answered: the first
  //! declared standby. Empty when none did (another source's answer does not count).
  std::string failover_candidate(const std::vector<std::string>& answered) const;
  //! Whether the source was named to the plant: the active one, a standby, one a request asked
  //! for (pending or done), or one applied before. Any other is recorded, never applied.
  bool named(const std::string& source) const;

  //! Who takes over, and why.
  struct Takeover {
    std::string to;
    HandoverReason reason = HandoverReason::failover;
  };
  //! The active source is lost (its writer gone, or too many ticks missed): the failover
  //! candidate among those that answered, if any.
  std::optional<Takeover> on_lost(const std::vector<std::string>& answered) const;
  //! The active source, handed over to, has not answered its first tick in time: back to the
  //! previous one, if that answered; none otherwise (and none when it was not handed over to).
  std::optional<Takeover> on_overdue(const std::vector<std::string>& answered) const;

  //! A handover asked for: `to` from tick at_tick on (-1: the next tick run).
  void request(std::string to, std::int64_t at_tick, std::int64_t request_id = -1);
  //! The source to apply from tick k on, if a request is due (one a tick; recorded). Call
  //! before tick k's sensors go out. A request for the source already applied changes nothing
  //! and is no handover; one with an id is answered (announced: that source from tick k).
  std::optional<std::string> due_at(std::int64_t k);
  //! Changes the active source from tick k on (failover, reverted); announced at once.
  void change(std::int64_t k, const std::string& to, HandoverReason reason);
  //! Whether the active source was handed over to and has not answered since.
  bool awaiting_first_answer() const { return awaiting_first_answer_; }
  //! The active source's command was applied: a requested handover to it is announced now (so
  //! an announcement names only a source whose commands are applied).
  void answered();

  const std::vector<Handover>& handovers() const { return handovers_; }

 private:
  void announce(std::int64_t k, HandoverReason reason, std::int64_t request_id);

  AuthorityAnnouncer* announcer_;
  std::string active_, previous_;
  std::vector<std::string> standbys_;
  struct Pending {
    std::string to;
    std::int64_t at_tick = -1;
    std::int64_t request_id = -1;
  };
  std::vector<Pending> pending_;
  std::set<std::int64_t> requested_;  //!< request ids taken: one sent again is the same request
  std::vector<Handover> handovers_;
  bool awaiting_first_answer_ = false;
};

}  // namespace tecs::engine
