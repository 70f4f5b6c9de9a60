#pragma once
// Starting, watching and stopping the processes of an integration test, bounded in time.

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include "tree_paths.hpp"

extern char** environ;

namespace tecs::testing {

namespace fs = std::filesystem;

inline fs::path bin_dir() { return tecs::testing::binary_dir() / "bin"; }

inline fs::path fresh_dir(const std::string& name) {
  fs::path d = tecs::testing::binary_dir() / "test_output" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

//! A shipped scenario with its duration (and optionally other lines) replaced, written to dir.
inline fs::path scenario_copy(const fs::path& dir, const std::string& shipped, double duration_s, const std::string& extra_from = "",
                              const std::string& extra_to = "") {
  std::string yaml = read_text(tecs::testing::source_dir() / "scenarios" / shipped);
  const auto at = yaml.find("duration_s:");
  yaml.replace(at, yaml.find('\n', at) - at, "duration_s: " + std::to_string(duration_s));
  if (!extra_from.empty()) {
    const auto e = yaml.find(extra_from);
    if (e != std::string::npos) yaml.replace(e, extra_from.size(), extra_to);
  }
  fs::path p = dir / shipped;
  std::ofstream(p) << yaml;
  return p;
}

//! The shipped station keeping at 100 Hz (control, integration and output every 0.01 s) for
//! duration_s, written to dir: a short real-time run.
inline fs::path station_keeping_at_100_hz(const fs::path& dir, double duration_s) {
  fs::path scenario = scenario_copy(dir, "station_keeping.yaml", duration_s, "control_rate_Hz: 10", "control_rate_Hz: 100");
  std::string yaml = read_text(scenario);
  for (const std::string key : {"step_s: 0.1", "output_interval_s: 10"}) {
    const auto at = yaml.find(key);
    if (at == std::string::npos) throw std::runtime_error("station_keeping.yaml has no '" + key + "'");
    yaml.replace(at, key.size(), key.substr(0, key.find(':')) + ": 0.01");
  }
  std::ofstream(scenario) << yaml;
  return scenario;
}

//! Runs a shell command line, stdout and stderr to log, sent SIGTERM after timeout_s and SIGKILL
//! 30 s later (a launcher that will not stop cannot hang the test). Returns the
//! exit status (124 on timeout, as coreutils timeout).
inline int run_logged(const std::string& command, const fs::path& log, int timeout_s = 120) {
  const std::string line = "timeout -k 30 " + std::to_string(timeout_s) + " " + command + " > '" + log.string() + "' 2>&1";
  const int s = std::system(line.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128 + WTERMSIG(s);
}

//! A process started in the background with its output to a log; stopped (by pid) when destroyed.
class Background {
 public:
  Background(const std::string& command, const fs::path& log) {
    const std::string line = "exec " + command + " > '" + log.string() + "' 2>&1";
    const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
    posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ);
  }
  ~Background() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGTERM);
      wait_for(10.0);
      if (!done_) kill(pid_, SIGKILL);
      wait_for(5.0);
    }
  }
  //! Waits up to timeout_s for the process to end; returns true if it did.
  bool wait_for(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!done_ && std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        done_ = true;
        status_ = status;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return done_;
  }
  //! Whether the process has ended, without waiting.
  bool finished() {
    int status = 0;
    if (!done_ && waitpid(pid_, &status, WNOHANG) == pid_) {
      done_ = true;
      status_ = status;
    }
    return done_;
  }
  int exit_code() const { return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_); }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = 0;
  bool done_ = false;
  int status_ = 0;
};

//! Waits (bounded) until pred() holds; returns whether it did.
template <typename Pred>
bool eventually(Pred pred, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return pred();
}

inline std::size_t line_count(const fs::path& p) {
  const std::string t = read_text(p);
  return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
}

}  // namespace tecs::testing
