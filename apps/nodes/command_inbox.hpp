#pragma once
// The plant's inbox for the commands answering one tick, filled by DDS listeners on the
// command readers (on DDS's receive thread, as each command is delivered). Either the rate
// group waits on it (real-time mode: woken once, when the last command it needs is in), or
// the inbox calls on_complete itself, on the receive thread, with the tick's commands
// (lockstep mode: the next tick starts with no hand-off between threads).

#include <cstdint>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/data_listener.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::nodes {

class CommandInbox {
 public:
  //! The commands of a tick that have arrived.
  struct Commands {
    std::optional<core::ReelCommand> reel;
    std::optional<core::CrawlerCommand> crawler;
  };
  //! Called once per expected tick, on DDS's receive thread, with no lock of the inbox held
  //! (so it may call expect()). What it throws goes to error().
  using OnComplete = std::function<void(const Commands&)>;

  CommandInbox(const dds::Reader<tecs_msg_ReelCommand>& reel, const dds::Reader<tecs_msg_CrawlerCommand>& crawler,
               bool want_reel, bool want_crawler, OnComplete on_complete = nullptr);

  //! From now on keep the commands answering `tick` (others are dropped). Call before the
  //! tick's telemetry is written, so that no answer can come before it is expected.
  void expect(std::int64_t tick);
  //! Waits until every wanted command of the expected tick is in, a listener failed (error()),
  //! or until `until` (on CLOCK_MONOTONIC, as monotonic_ns()). Returns what has arrived.
  Commands wait_until(std::int64_t until_monotonic_ns);
  //! What has arrived for the expected tick so far.
  Commands arrived();
  //! A failure in a listener (taking a command failed, on_complete threw), if one happened.
  std::optional<std::string> error();
  //! Detaches the listeners, waiting for a call in progress; none comes after.
  void detach();
  //! Whether every wanted command is in.
  static bool complete(const Commands& c, bool want_reel, bool want_crawler) {
    return (!want_reel || c.reel) && (!want_crawler || c.crawler);
  }

 private:
  // Takes from one reader into commands_; calls on_complete_ if that completed the tick.
  template <typename Message, typename Command>
  void take(const dds::Reader<Message>& reader, std::optional<Command> Commands::*slot);
  void fail(const std::string& what);

  const dds::Reader<tecs_msg_ReelCommand>& reel_;
  const dds::Reader<tecs_msg_CrawlerCommand>& crawler_;
  const bool want_reel_, want_crawler_;
  const OnComplete on_complete_;
  std::mutex lock_;
  std::condition_variable arrived_;
  std::int64_t expected_ = -1;
  bool delivered_ = false;  // on_complete_ has had the expected tick's commands
  Commands commands_;
  std::optional<std::string> error_;
  // Last, so that they detach before the rest goes.
  std::optional<dds::DataListener> reel_listener_;
  std::optional<dds::DataListener> crawler_listener_;
};

}  // namespace tecs::nodes
