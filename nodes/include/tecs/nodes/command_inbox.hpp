#pragma once
// The plant's inbox for the actuator commands answering one tick (tecs/ActuatorCommand), filled
// by a DDS listener on DDS's receive thread as they are delivered. It keeps the command of
// every source that answers the tick (a hot standby's, one being swapped in). Either the rate
// group waits on it (real time: woken once, when the active source's command is in) or the
// inbox calls on_complete itself, on the receive thread (lockstep: the next tick starts with no
// hand-off), when the active source's command is in and every other source that answered the
// tick before has answered this one too: in lockstep a standby is kept in step (it computes
// every tick, and none is lost from its mailbox), until it is gone or dropped.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/data_listener.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/readers.hpp"

namespace tecs::nodes {

class CommandInbox {
 public:
  //! Called once per expected tick, on the thread that completed it (DDS's receive thread, or
  //! the caller of set_active), with no lock of the inbox held (so it may call expect()), with
  //! the active source's command. What it throws goes to error().
  using OnComplete = std::function<void(const core::ActuatorCommand&)>;

  //! segment_count sizes the commands kept (no allocation per tick for the sources seen).
  CommandInbox(const dds::ActuatorCommandReader& reader, std::size_t segment_count, std::string active_source,
               OnComplete on_complete = nullptr);

  //! Lockstep: the first expected tick also waits for these sources (the standbys, in step
  //! from tick 0), not only for the active one; after it, a source is waited for while it
  //! answered the tick before. Call before the first expect().
  void wait_from_the_start_for(const std::vector<std::string>& sources);
  //! From now on keep the commands answering `tick` (others are dropped). Call before the
  //! tick's sensors are written, so that no answer can come before it is expected.
  void expect(std::int64_t tick);
  //! The source whose command completes a tick. If its command of the expected tick is already
  //! in, the tick completes now (on_complete on this thread, or the waiter wakes).
  void set_active(const std::string& source);
  //! Waits until the expected tick's active command is in, a listener failed (error()), or
  //! until `until` (CLOCK_MONOTONIC ns). Copies it into `out` and returns true when it is in.
  bool wait_until(std::int64_t until_monotonic_ns, core::ActuatorCommand& out);
  //! Whether the expected tick's command of the active source is in.
  bool arrived();
  //! The sources whose command of the expected tick is in.
  std::vector<std::string> answered();
  //! Copies `source`'s command of the expected tick into `out`; false when it is not in.
  bool command_of(const std::string& source, core::ActuatorCommand& out);
  //! command_of, for the command the tick takes (a failover's): counted as taken from it.
  bool take_command_of(const std::string& source, core::ActuatorCommand& out);

  //! What one source sent: its commands that answered an expected tick, and how many of them
  //! the plant took as the tick's command (the active source's, delivered or waited for).
  struct SourceCount {
    std::string source;
    std::int64_t first_tick = -1;  //!< of its first answer; -1: none yet
    std::int64_t answers = 0;
    std::int64_t taken = 0;
  };
  //! Every source heard or named, in the order first heard.
  std::vector<SourceCount> counts();
  //! Whether `source`'s writer is still matched (true while it has sent nothing yet: unknown).
  bool source_alive(const std::string& source);
  //! The sources the expected tick waits for besides the active one (they answered the tick
  //! before) that have not answered it yet.
  std::vector<std::string> lagging();
  //! Stops waiting for `source` on the expected tick (gone, or stuck); it is waited for again
  //! once it answers a tick. Completes the tick now if that was all it waited for.
  void drop(const std::string& source);
  //! A failure in the listener (taking a command failed, on_complete threw), if one happened.
  std::optional<std::string> error();
  //! Detaches the listener, waiting for a call in progress; none comes after.
  void detach();

 private:
  struct Source {
    std::string name;
    dds_instance_handle_t writer = 0;  //!< of its last command
    bool in = false;                   //!< its command of the expected tick is in `command`
    bool required = false;             //!< lockstep: the expected tick waits for it (it answered the one before)
    bool from_start = false;           //!< lockstep: the first expected tick waits for it (a standby)
    SourceCount count;
    core::ActuatorCommand command;
  };
  void take();
  void fail(const std::string& what);
  Source& source(const std::string& name);  // lock_ held
  // The active source's command is in and not yet delivered: deliver it (lock_ held on entry;
  // released for on_complete).
  void complete_if_in(std::unique_lock<std::mutex>& held);
  bool all_in() const;  // lock_ held: the active's, and every required one's

  const dds::ActuatorCommandReader& reader_;
  const std::size_t segment_count_;
  const OnComplete on_complete_;
  std::mutex lock_;
  std::condition_variable arrived_;
  std::int64_t expected_ = -1;
  std::string active_;
  bool delivered_ = false;            // on_complete_ has had the expected tick's command
  std::vector<Source> sources_;       // every source heard, in the order first heard
  core::ActuatorCommand delivering_;  // the copy on_complete_ gets, outside the lock
  std::optional<std::string> error_;
  std::optional<dds::DataListener> listener_;  // last, so that it detaches before the rest goes
};

}  // namespace tecs::nodes
