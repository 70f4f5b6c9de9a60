#include "command_inbox.hpp"

#include <chrono>

namespace tecs::nodes {

CommandInbox::CommandInbox(const dds::Reader<tecs_msg_ReelCommand>& reel,
                           const dds::Reader<tecs_msg_CrawlerCommand>& crawler, bool want_reel, bool want_crawler,
                           OnComplete on_complete)
    : reel_(reel), crawler_(crawler), want_reel_(want_reel), want_crawler_(want_crawler), on_complete_(std::move(on_complete)) {
  auto fail = [this](const std::string& what) { this->fail(what); };
  reel_listener_.emplace(reel.handle(), [this] { take(reel_, &Commands::reel); }, fail);
  crawler_listener_.emplace(crawler.handle(), [this] { take(crawler_, &Commands::crawler); }, fail);
}

void CommandInbox::expect(std::int64_t tick) {
  std::lock_guard<std::mutex> hold(lock_);
  expected_ = tick;
  delivered_ = false;
  commands_ = {};
}

template <typename Message, typename Command>
void CommandInbox::take(const dds::Reader<Message>& reader, std::optional<Command> Commands::*slot) {
  Commands complete_commands;
  {
    std::lock_guard<std::mutex> hold(lock_);
    reader.take([&](const Message& c) {
      if (c.stamp.tick == expected_ && !(commands_.*slot)) commands_.*slot = dds::from_msg(c);
    });
    // Nothing is expected before the first tick's telemetry goes out.
    if (expected_ < 0 || delivered_ || error_ || !complete(commands_, want_reel_, want_crawler_)) return;
    arrived_.notify_one();
    if (!on_complete_) return;
    delivered_ = true;
    complete_commands = commands_;
  }
  on_complete_(complete_commands);
}

void CommandInbox::fail(const std::string& what) {
  std::lock_guard<std::mutex> hold(lock_);
  if (!error_) error_ = what;
  arrived_.notify_one();
}

std::optional<std::string> CommandInbox::error() {
  std::lock_guard<std::mutex> hold(lock_);
  return error_;
}

CommandInbox::Commands CommandInbox::wait_until(std::int64_t until_monotonic_ns) {
  // steady_clock is CLOCK_MONOTONIC on Linux, the clock of monotonic_ns().
  const std::chrono::steady_clock::time_point until{std::chrono::nanoseconds(until_monotonic_ns)};
  std::unique_lock<std::mutex> held(lock_);
  arrived_.wait_until(held, until, [&] { return error_ || complete(commands_, want_reel_, want_crawler_); });
  return commands_;
}

CommandInbox::Commands CommandInbox::arrived() {
  std::lock_guard<std::mutex> hold(lock_);
  return commands_;
}

void CommandInbox::detach() {
  reel_listener_.reset();
  crawler_listener_.reset();
}

}  // namespace tecs::nodes
