#pragma once
// Starts a plan's nodes and watches them to the end of the run, by each node's policy
// (launch_plan.hpp NodePolicy): a node that may be restarted is, while the run goes on; a
// controller with a running peer (a standby pair) may die and the run goes on; the time
// master's end, or any other death, ends the run: the others stop on the final tick, or are sent
// SIGTERM after a grace period, and SIGKILL 5 s after that. Every start, exit and restart is in
// launch.json.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <sys/types.h>

#include "tecs/launch/launch_plan.hpp"
#include "tecs/launch/launch_record.hpp"
#include "tecs/launch/spawn.hpp"

namespace tecs::launch {

//! The processes a supervisor starts and reaps: the system's (PosixProcesses), or a test's.
class Processes {
 public:
  virtual ~Processes() = default;
  virtual pid_t start(const std::vector<std::string>& argv) = 0;
  //! A child that has ended since the last call: its pid and wait status; none: none has.
  virtual std::optional<std::pair<pid_t, int>> reap() = 0;
  virtual void signal(pid_t pid, int signal) = 0;
  //! Lets time pass between polls (20 ms).
  virtual void pause() = 0;
  //! Seconds on a monotonic clock.
  virtual double now_s() const = 0;
};

//! The system's processes. watched: each started with TECS_LAUNCHER_PID (this process), so that
//! it stops when this process dies (exec/launcher_watch.hpp); false: they run on (--detach).
class PosixProcesses final : public Processes {
 public:
  explicit PosixProcesses(bool watched = true);
  pid_t start(const std::vector<std::string>& argv) override;
  std::optional<std::pair<pid_t, int>> reap() override;
  void signal(pid_t pid, int signal) override;
  void pause() override;
  double now_s() const override;

 private:
  SpawnOptions options_;
  std::vector<pid_t> started_;  // not yet reaped
};

class Supervisor {
 public:
  Supervisor(const LaunchPlan& plan, Processes& processes, LaunchRecord& record);
  //! Until every node started has ended. stop(): a stop asked for (SIGINT/SIGTERM), and which
  //! signal; then every node is sent SIGTERM. Returns the launcher's exit status by the one
  //! table (core/run_result.hpp): 0, 1 (a node died or had to be killed), 2 (stopped by a
  //! signal), 3 (lost data).
  int run(const std::function<int()>& stop_signal);

 private:
  struct Child {
    const PlannedNode* node = nullptr;
    pid_t pid = 0;
    bool running = true;
    bool forced = false;  // still running at the end of the grace period: sent SIGTERM (then SIGKILL)
    int respawns = 0;
  };
  void start_all();
  void say_left_out(const PlannedNode& node);
  void on_exit(Child& c, int status);
  bool respawn(Child& c, int status);
  bool backed(const Child& c) const;
  void end_run(double grace_s);
  void stop_all(int signal);
  void force_stragglers();
  Child* child_of(pid_t pid);

  const LaunchPlan& plan_;
  Processes& processes_;
  LaunchRecord& record_;
  std::vector<Child> children_;
  int exit_status_ = 0;
  bool stopping_ = false;
  bool signalled_ = false;                           // a stop was asked for
  double stop_deadline_s_ = 0.0;                     // while stopping: when the stragglers are sent SIGTERM, then SIGKILL
  static constexpr double kForcedStopGrace_s = 5.0;  // from SIGTERM to SIGKILL
};

}  // namespace tecs::launch
