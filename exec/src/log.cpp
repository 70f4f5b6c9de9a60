#include "tecs/exec/log.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include <unistd.h>

#include <spdlog/async.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include "tecs/exec/real_time_priority.hpp"

namespace tecs::exec::log {

namespace {

constexpr std::size_t kQueueLines = 8192;
constexpr const char* kPattern = "%Y-%m-%d %H:%M:%S.%e %^%-5l%$ %n %v";
constexpr std::int64_t kNoTick = INT64_MIN;
std::atomic<std::int64_t> g_tick{kNoTick};
std::atomic<std::int64_t> g_time_ns{0};
std::atomic<bool> g_running{false};
std::atomic<int> g_console_level{spdlog::level::info};

}  // namespace

std::optional<spdlog::level::level_enum> parse_level(const std::string& name) {
  static const spdlog::level::level_enum levels[] = {spdlog::level::trace, spdlog::level::debug, spdlog::level::info,
                                                     spdlog::level::warn,  spdlog::level::err,   spdlog::level::critical,
                                                     spdlog::level::off};
  for (std::size_t i = 0; i < std::size(kLevels); ++i) {
    if (name == kLevels[i]) return levels[i];
  }
  if (name == "warning") return spdlog::level::warn;
  if (name == "err") return spdlog::level::err;
  return std::nullopt;
}

spdlog::level::level_enum effective_level(const std::string& asked, const char* environment, bool terminal) {
  auto known = [](const std::string& what, const std::string& name) {
    const auto l = parse_level(name);
    if (!l) throw std::invalid_argument(what + " " + name + ": expected trace, debug, info, warn, error, critical or off");
    return *l;
  };
  if (!asked.empty()) return known("--log-level", asked);
  if (environment && *environment) return known("SPDLOG_LEVEL=", environment);
  return terminal ? spdlog::level::info : spdlog::level::warn;
}

void init(const std::string& node, const Options& options) {
  shutdown();
  // getenv races only with setenv, which nothing in TECS calls.
  const auto level =
      effective_level(options.level, std::getenv("SPDLOG_LEVEL"), isatty(STDERR_FILENO) == 1);  // NOLINT(concurrency-mt-unsafe)
  std::vector<spdlog::sink_ptr> sinks;
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(level);
  g_console_level = level;
  sinks.push_back(console);
  auto logger_level = level;
  if (!options.file.empty()) {
    const std::filesystem::path path(options.file);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::shared_ptr<spdlog::sinks::basic_file_sink_mt> file;
    try {
      file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(options.file, true);
    } catch (const spdlog::spdlog_ex& e) {
      throw std::runtime_error("--log-file " + options.file + ": " + e.what());
    }
    file->set_level(std::min(level, spdlog::level::info));
    sinks.push_back(file);
    logger_level = std::min(level, spdlog::level::info);
  }
  spdlog::init_thread_pool(kQueueLines, 1);
  auto logger = std::make_shared<spdlog::async_logger>(node, sinks.begin(), sinks.end(), spdlog::thread_pool(),
                                                       spdlog::async_overflow_policy::overrun_oldest);
  logger->set_pattern(kPattern);
  logger->set_level(logger_level);
  logger->flush_on(spdlog::level::warn);
  spdlog::set_default_logger(logger);
  spdlog::flush_every(std::chrono::seconds(1));
  g_running = true;
  if (announced_rt_priority() > 0) {
    spdlog::info("{}running under SCHED_FIFO at priority {}", sim_time_prefix(), announced_rt_priority());
  } else if (announced_background()) {
    spdlog::info("{}running under SCHED_BATCH (yields to the nodes on its CPU)", sim_time_prefix());
  }
}

std::string console_level_name() {
  const auto level = static_cast<spdlog::level::level_enum>(g_console_level.load());
  return level == spdlog::level::err ? "error"
         : level == spdlog::level::warn
             ? "warn"
             : std::string(spdlog::level::to_string_view(level).data(), spdlog::level::to_string_view(level).size());
}

void set_sim_time(std::int64_t tick, std::int64_t time_ns) {
  g_time_ns.store(time_ns, std::memory_order_relaxed);
  g_tick.store(tick, std::memory_order_release);
}

void clear_sim_time() { g_tick.store(kNoTick, std::memory_order_release); }

std::string sim_time_prefix() {
  const std::int64_t tick = g_tick.load(std::memory_order_acquire);
  if (tick == kNoTick) return "[tick -] ";
  return fmt::format("[tick {}, {:.3f} s] ", tick, static_cast<double>(g_time_ns.load(std::memory_order_relaxed)) * 1e-9);
}

void shutdown() {
  if (!g_running.exchange(false)) return;
  const auto pool = spdlog::thread_pool();
  // Let the writer empty the queue first, so that the count below is posted with room to spare
  // (posted to a full queue, it would drop one line more than it says).
  for (int i = 0; pool && pool->queue_size() > 0 && i < 5000; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::size_t dropped = pool ? pool->overrun_counter() : 0;
  if (dropped > 0) spdlog::warn("{}{} log lines dropped: the log queue ({} lines) was full", sim_time_prefix(), dropped, kQueueLines);
  spdlog::default_logger()->flush();
  const std::string name = spdlog::default_logger()->name();
  const auto level = spdlog::default_logger()->level();
  spdlog::shutdown();
  // Whatever is logged after (a static destructor, say) goes straight to stderr.
  auto after = std::make_shared<spdlog::logger>(name, std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  after->set_pattern(kPattern);
  after->set_level(level);
  spdlog::set_default_logger(after);
}

}  // namespace tecs::exec::log
