#include "tecs/launch/supervisor.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <system_error>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "tecs/core/node_names.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/exec/launcher_watch.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/launch/spawn.hpp"

namespace tecs::launch {

namespace {

namespace names = core::names;

// The exit status a node's wait status stands for; a node killed by a signal failed.
core::ExitStatus exit_of(int status) { return WIFEXITED(status) ? core::node_exit_status(WEXITSTATUS(status)) : core::ExitStatus::failed; }

}  // namespace

PosixProcesses::PosixProcesses(bool watched) {
  if (watched) options_.environment = {std::string(exec::kLauncherPidVariable) + "=" + std::to_string(getpid())};
}

pid_t PosixProcesses::start(const std::vector<std::string>& argv) {
  const pid_t pid = spawn(argv, options_);
  started_.push_back(pid);
  return pid;
}

// Only the processes it started, each by its pid: a wait for any child (-1) would also take the
// `ip` and `iptables` commands that another thread of the launcher runs and waits for (a run's
// hosts, their cuts), and leave that thread waiting for a child that is gone.
std::optional<std::pair<pid_t, int>> PosixProcesses::reap() {
  for (auto it = started_.begin(); it != started_.end(); ++it) {
    const pid_t pid = *it;
    int status = 0;
    const pid_t got = waitpid(pid, &status, WNOHANG);
    if (got == 0 || (got < 0 && errno == EINTR)) continue;
    started_.erase(it);
    if (got < 0) {  // not a child any more (ECHILD): gone, its status unknown; counted as failed
      exec::log::error("node pid {}: cannot wait for it: {}", pid, std::generic_category().message(errno));
      status = 1 << 8;
    }
    return std::make_pair(pid, status);
  }
  return std::nullopt;
}

void PosixProcesses::signal(pid_t pid, int signal) { kill(pid, signal); }
void PosixProcesses::pause() { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }
double PosixProcesses::now_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

Supervisor::Supervisor(const LaunchPlan& plan, Processes& processes, LaunchRecord& record)
    : plan_(plan), processes_(processes), record_(record) {}

// --without: the node's command line on stdout (and in launch.json), whatever the log level.
void Supervisor::say_left_out(const PlannedNode& node) {
  const bool controller = node.name == names::kReelController;
  exec::say("tecs launch: without {}: start your own on DDS domain {}, partition {}{} within {} s, e.g.\n  {}", node.name, plan_.domain,
            plan_.partition, controller ? ", writing tecs/ActuatorCommand with source \"reel-controller\"" : "", plan_.match_timeout_s,
            command_line(node.argv));
  record_.json()["without"].push_back(node.name);
  record_.json()["left_out"][node.name] = command_line(node.argv);
}

void Supervisor::start_all() {
  for (const PlannedNode& node : plan_.nodes) {
    if (node.left_out) {
      say_left_out(node);
      continue;
    }
    children_.push_back({&node, processes_.start(node.argv)});
    record_.json()["nodes"][node.name] = {{"pid", children_.back().pid}, {"command", command_line(node.argv)}};
  }
  record_.save();
}

Supervisor::Child* Supervisor::child_of(pid_t pid) {
  for (auto& c : children_) {
    if (c.pid == pid) return &c;
  }
  return nullptr;
}

void Supervisor::stop_all(int signal) {
  for (auto& c : children_) {
    if (c.running) processes_.signal(c.pid, signal);
  }
}

void Supervisor::end_run(double grace_s) {
  stopping_ = true;
  stop_deadline_s_ = processes_.now_s() + grace_s;
}

// The end of a grace period: a node still running is sent SIGTERM, and one that was sent it a
// grace ago is killed (SIGKILL): a node stuck in its teardown, or one that does not heed SIGTERM,
// cannot keep the launch from ending. Its exit ("killed by signal 9") fails the run.
void Supervisor::force_stragglers() {
  stop_deadline_s_ = processes_.now_s() + kForcedStopGrace_s;
  for (auto& c : children_) {
    if (!c.running) continue;
    if (c.forced) {
      exec::log::error("node {} (pid {}) did not stop {} s after SIGTERM; killing it (SIGKILL)", c.node->name, c.pid, kForcedStopGrace_s);
      processes_.signal(c.pid, SIGKILL);
      continue;
    }
    exec::log::warn("node {} (pid {}) did not stop; sent SIGTERM", c.node->name, c.pid);
    processes_.signal(c.pid, SIGTERM);
    c.forced = true;
  }
}

// A node that may be restarted is, while the run goes on (the plant waits for it).
bool Supervisor::respawn(Child& c, int status) {
  const std::string& node = c.node->name;
  const int limit = c.node->policy.respawns;
  if (stopping_ || exit_of(status) == core::ExitStatus::success || c.respawns >= limit) return false;
  ++c.respawns;
  exec::log::warn("node {} (pid {}) died: {}; restarting it ({} of {})", node, c.pid, describe_wait_status(status), c.respawns, limit);
  const pid_t old_pid = c.pid;
  c.pid = processes_.start(c.node->argv);
  c.running = true;
  record_.json()["respawns"].push_back({{"node", node}, {"pid", old_pid}, {"exit", describe_wait_status(status)}, {"new_pid", c.pid}});
  record_.json()["nodes"][node]["pid"] = c.pid;
  record_.json()["nodes"][node].erase("exit");
  record_.save();
  return true;
}

// Whether one of the node's peers (its standby, or the controller it stands by) still runs.
bool Supervisor::backed(const Child& c) const {
  const auto& peers = c.node->policy.peers;
  return std::any_of(children_.begin(), children_.end(),
                     [&](const Child& o) { return o.running && std::find(peers.begin(), peers.end(), o.node->name) != peers.end(); });
}

void Supervisor::on_exit(Child& c, int status) {
  const std::string& node = c.node->name;
  c.running = false;
  record_.json()["nodes"][node]["exit"] = describe_wait_status(status);
  const core::ExitStatus exit = exit_of(status);
  const bool ok = exit == core::ExitStatus::success;
  if (c.forced && node == names::kRecorder && !signalled_ && exit_status_ == 0) {
    // It had not seen the final tick: the recording ends early, and its tail is not even
    // counted as lost (the recorder cannot know how many ticks it missed).
    exec::log::error("the recorder had not caught up when it was stopped: {} ends before the final tick (see recording.json)",
                     (plan_.out / "recording.mcap").string());
    exit_status_ = core::exit_code(core::ExitStatus::lost_data);
  }
  if (c.node->policy.time_master && exit == core::ExitStatus::lost_data) {
    exec::log::error("the plant ran, but lost data: see {} and logs/plant.log", (plan_.out / "recording.json").string());
    exit_status_ = core::exit_code(core::ExitStatus::lost_data);
    end_run(5.0);
    return;
  }
  if (exit == core::ExitStatus::lost_data && !c.node->policy.time_master) {
    // It ran to its end but could not write a file (a full disk): not a death.
    exec::log::error("node {} (pid {}) ended, but lost data (see its log)", node, c.pid);
    if (exit_status_ == 0) exit_status_ = core::exit_code(core::ExitStatus::lost_data);
    return;
  }
  if (respawn(c, status)) return;
  if (!stopping_ && !ok && backed(c)) {
    const std::string& peer = c.node->policy.peers.front();
    exec::log::warn(
        "node {} (pid {}) died: {}{}", node, c.pid, describe_wait_status(status),
        node == names::kStandbyController ? "; the active controller goes on without a standby" : "; the plant fails over to " + peer);
    return;
  }
  if (!stopping_ && (!ok || c.node->policy.time_master)) {
    if (!ok) {
      exec::log::error("node {} (pid {}) died: {}; stopping the run", node, c.pid, describe_wait_status(status));
      exit_status_ = 1;
    }
    // The plant finished (or a node died): the others stop on the final tick; give them a moment.
    end_run(ok ? 5.0 : 1.0);
    if (!ok) stop_all(SIGTERM);
  } else if (!ok && exit_status_ == 0 && exit != core::ExitStatus::stopped) {
    exec::log::error("node {} (pid {}) ended: {}", node, c.pid, describe_wait_status(status));
    exit_status_ = 1;
  }
}

int Supervisor::run(const std::function<int()>& stop_signal) {
  start_all();
  while (std::any_of(children_.begin(), children_.end(), [](const Child& c) { return c.running; })) {
    const int sig = stop_signal();
    signalled_ = signalled_ || sig != 0;
    if (sig != 0 && !stopping_) {
      exec::log::warn("{}: stopping every node", describe_signal(sig));
      stop_all(SIGTERM);
      exit_status_ = core::exit_code(core::ExitStatus::stopped);
      end_run(10.0);
    }
    if (auto exited = processes_.reap()) {
      if (Child* c = child_of(exited->first)) on_exit(*c, exited->second);
      continue;
    }
    if (stopping_ && processes_.now_s() > stop_deadline_s_) force_stragglers();
    processes_.pause();
  }
  return exit_status_;
}

}  // namespace tecs::launch
