#include "tecs/nodes/command_inbox.hpp"

#include <chrono>

#include "tecs/exec/log.hpp"

namespace tecs::nodes {

CommandInbox::CommandInbox(const dds::ActuatorCommandReader& reader, std::size_t segment_count, std::string active_source,
                           OnComplete on_complete)
    : reader_(reader), segment_count_(segment_count), on_complete_(std::move(on_complete)), active_(std::move(active_source)) {
  source(active_);
  delivering_.reel_rate_m_per_s.assign(segment_count, 0.0);
  listener_.emplace(
      reader.handle(), [this] { take(); }, [this](const std::string& what) { fail(what); });
}

CommandInbox::Source& CommandInbox::source(const std::string& name) {
  for (auto& s : sources_) {
    if (s.name == name) return s;
  }
  Source s;
  s.name = name;
  s.count.source = name;
  s.command.reel_rate_m_per_s.assign(segment_count_, 0.0);
  sources_.push_back(std::move(s));
  return sources_.back();
}

void CommandInbox::wait_from_the_start_for(const std::vector<std::string>& names) {
  std::lock_guard<std::mutex> hold(lock_);
  for (const auto& name : names) source(name).from_start = true;
}

void CommandInbox::expect(std::int64_t tick) {
  std::lock_guard<std::mutex> hold(lock_);
  const bool first = expected_ < 0;
  for (auto& s : sources_) {
    s.required = first ? s.from_start : s.in && tick == expected_ + 1;  // in step from tick 0, or it answered the tick before
    s.in = false;
  }
  expected_ = tick;
  delivered_ = false;
}

bool CommandInbox::all_in() const {
  for (const auto& s : sources_) {
    if (s.name == active_ ? !s.in : (s.required && !s.in)) return false;
  }
  return true;
}

std::vector<std::string> CommandInbox::lagging() {
  std::lock_guard<std::mutex> hold(lock_);
  std::vector<std::string> names;
  for (const auto& s : sources_) {
    if (s.name != active_ && s.required && !s.in) names.push_back(s.name);
  }
  return names;
}

void CommandInbox::drop(const std::string& name) {
  std::unique_lock<std::mutex> held(lock_);
  source(name).required = false;
  complete_if_in(held);
}

void CommandInbox::set_active(const std::string& name) {
  std::unique_lock<std::mutex> held(lock_);
  active_ = name;
  source(name);
  complete_if_in(held);
}

void CommandInbox::take() {
  std::unique_lock<std::mutex> held(lock_);
  reader_.take_with_writer([&](const dds::ReceivedCommand& c, dds_instance_handle_t writer) {
    Source& s = source(std::string(c.source()));
    s.writer = writer;
    if (c.tick() != expected_ || s.in) return;
    c.decode(s.command);
    s.in = true;
    if (s.count.answers++ == 0) {
      s.count.first_tick = expected_;
      exec::log::info("tick {}: the first tecs/ActuatorCommand of source {}", expected_, s.name);
    }
  });
  complete_if_in(held);
}

void CommandInbox::complete_if_in(std::unique_lock<std::mutex>& held) {
  // Nothing is expected before the first tick's sensors go out.
  if (expected_ < 0 || delivered_ || error_) return;
  const Source& a = source(active_);
  if (!a.in) return;
  arrived_.notify_one();
  if (!on_complete_ || !all_in()) return;
  delivered_ = true;
  ++source(active_).count.taken;
  delivering_ = a.command;
  held.unlock();
  on_complete_(delivering_);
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

bool CommandInbox::wait_until(std::int64_t until_monotonic_ns, core::ActuatorCommand& out) {
  // steady_clock is CLOCK_MONOTONIC on Linux, the clock of exec::monotonic_ns().
  const std::chrono::steady_clock::time_point until{std::chrono::nanoseconds(until_monotonic_ns)};
  std::unique_lock<std::mutex> held(lock_);
  arrived_.wait_until(held, until, [&] { return error_ || source(active_).in; });
  Source& a = source(active_);
  if (a.in) {
    out = a.command;
    ++a.count.taken;
  }
  return a.in;
}

bool CommandInbox::arrived() {
  std::lock_guard<std::mutex> hold(lock_);
  return source(active_).in;
}

std::vector<std::string> CommandInbox::answered() {
  std::lock_guard<std::mutex> hold(lock_);
  std::vector<std::string> names;
  for (const auto& s : sources_) {
    if (s.in) names.push_back(s.name);
  }
  return names;
}

bool CommandInbox::command_of(const std::string& name, core::ActuatorCommand& out) {
  std::lock_guard<std::mutex> hold(lock_);
  const Source& s = source(name);
  if (s.in) out = s.command;
  return s.in;
}

bool CommandInbox::take_command_of(const std::string& name, core::ActuatorCommand& out) {
  std::lock_guard<std::mutex> hold(lock_);
  Source& s = source(name);
  if (!s.in) return false;
  out = s.command;
  ++s.count.taken;
  return true;
}

std::vector<CommandInbox::SourceCount> CommandInbox::counts() {
  std::lock_guard<std::mutex> hold(lock_);
  std::vector<SourceCount> all;
  for (const auto& s : sources_) all.push_back(s.count);
  return all;
}

bool CommandInbox::source_alive(const std::string& name) {
  std::lock_guard<std::mutex> hold(lock_);
  const Source& s = source(name);
  return s.writer == 0 || reader_.writer_matched(s.writer);
}

void CommandInbox::detach() { listener_.reset(); }

}  // namespace tecs::nodes
