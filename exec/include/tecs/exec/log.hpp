#pragma once
// A node's log, through spdlog: every line with its wall time, level, the node's name and the
// node's sim time (tick and seconds, "tick -" before the run's first tick), e.g.
//   2026-12-17 11:02:03.123 info  plant [tick 1123000, 112300.000 s] station_keeping: completed
// Off the real-time path: the line is formatted where it is logged (so it carries the sim time
// of that moment) and written by spdlog's own thread from a bounded queue; a tick never waits
// for a write. When the queue is full the oldest line is dropped, counted, and the count is
// logged when the node ends (log::shutdown). Sinks: stderr, and a file when asked (tecs launch
// gives each node OUT/logs/NODE.log), which takes at least `info` whatever stderr shows.
// The level: --log-level, else the SPDLOG_LEVEL environment variable, else `info` when stderr
// is a terminal and `warn` when not (CI output stays short).

#include <cstdint>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

namespace tecs::exec::log {

struct Options {
  std::string level;  //!< trace, debug, info, warn, error, critical, off; empty: the default above
  std::string file;   //!< also write the log here (its folder is created); empty: stderr only
};

//! The level names --log-level takes, for a CLI check.
inline constexpr const char* kLevels[] = {"trace", "debug", "info", "warn", "error", "critical", "off"};

//! Parses a level name; std::nullopt when it is none of kLevels.
std::optional<spdlog::level::level_enum> parse_level(const std::string& name);

//! The level a node logs at given --log-level (may be empty), SPDLOG_LEVEL and whether stderr
//! is a terminal. Throws std::invalid_argument naming the option or variable when a level is unknown.
spdlog::level::level_enum effective_level(const std::string& asked, const char* environment, bool terminal);

//! Makes `node` the default logger (replacing any earlier one). Throws std::runtime_error when
//! the file cannot be opened (naming it) or a level is unknown.
void init(const std::string& node, const Options& options);

//! The level stderr shows, as --log-level spells it (for the nodes a launcher starts).
std::string console_level_name();

//! The node's sim time, for the lines logged from now on (any thread; lock-free).
void set_sim_time(std::int64_t tick, std::int64_t time_ns);
//! Back to "tick -" (before a run, or in a tool with no sim time).
void clear_sim_time();
//! "[tick K, T s] " or "[tick -] ".
std::string sim_time_prefix();

//! Flushes and stops the writer thread; logs how many lines were dropped, if any. Idempotent.
void shutdown();

//! init on construction, shutdown on destruction: a node's main holds one.
class Session {
 public:
  Session(const std::string& node, const Options& options) { init(node, options); }
  ~Session() { shutdown(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

//! A line at `level`, prefixed with the sim time (formatted here, written by spdlog's thread).
template <class... Args>
void at(spdlog::level::level_enum level, spdlog::format_string_t<Args...> f, Args&&... a) {
  if (spdlog::should_log(level)) spdlog::log(level, "{}{}", sim_time_prefix(), fmt::format(f, std::forward<Args>(a)...));
}
template <class... Args>
void trace(spdlog::format_string_t<Args...> f, Args&&... a) {
  at(spdlog::level::trace, f, std::forward<Args>(a)...);
}
template <class... Args>
void debug(spdlog::format_string_t<Args...> f, Args&&... a) {
  at(spdlog::level::debug, f, std::forward<Args>(a)...);
}
template <class... Args>
void info(spdlog::format_string_t<Args...> f, Args&&... a) {
  at(spdlog::level::info, f, std::forward<Args>(a)...);
}
template <class... Args>
void warn(spdlog::format_string_t<Args...> f, Args&&... a) {
  at(spdlog::level::warn, f, std::forward<Args>(a)...);
}
template <class... Args>
void error(spdlog::format_string_t<Args...> f, Args&&... a) {
  at(spdlog::level::err, f, std::forward<Args>(a)...);
}

}  // namespace tecs::exec::log
