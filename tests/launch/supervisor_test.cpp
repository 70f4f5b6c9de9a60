// The supervisor's policy table (launch/supervisor.hpp), against processes made up by the test:
// which death ends the run, which is restarted, which leaves it going, what the exit status is.
#include <gtest/gtest.h>

#include <csignal>
#include <deque>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "tecs/launch/supervisor.hpp"

namespace tecs::launch {
namespace {

// A wait status as the kernel makes them.
int exited(int code) { return (code & 0xff) << 8; }
int killed(int signal) { return signal & 0x7f; }

// Processes that end when the script says: at a time, with a status; a node sent SIGTERM ends
// at once with exit status 2 (stopped), as ours do, unless it is deaf to it (stuck in its
// teardown); SIGKILL ends any node at once.
class ScriptedProcesses final : public Processes {
 public:
  struct End {
    double at_s;
    std::string node;
    int status;
  };
  explicit ScriptedProcesses(std::vector<End> script) : script_(std::move(script)) {}

  pid_t start(const std::vector<std::string>& argv) override {
    const pid_t pid = next_pid_++;
    node_of_[pid] = argv.front();
    started.emplace_back(argv.front());
    return pid;
  }
  std::optional<std::pair<pid_t, int>> reap() override {
    if (!pending_.empty()) {
      auto r = pending_.front();
      pending_.pop_front();
      return r;
    }
    for (auto it = script_.begin(); it != script_.end(); ++it) {
      if (it->at_s > now_s_) continue;
      const pid_t pid = newest_pid_of(it->node);
      const int status = it->status;
      script_.erase(it);
      if (pid == 0) return std::nullopt;
      node_of_.erase(pid);
      return std::make_pair(pid, status);
    }
    return std::nullopt;
  }
  void signal(pid_t pid, int sig) override {
    signals.emplace_back(node_of_.count(pid) ? node_of_[pid] : "?", sig);
    if (node_of_.count(pid) == 0) return;
    if (sig == SIGKILL || (sig == SIGTERM && deaf_to_sigterm.count(node_of_[pid]) == 0)) {
      pending_.emplace_back(pid, sig == SIGKILL ? killed(SIGKILL) : exited(2));
      node_of_.erase(pid);
      ended_at_s[pid] = now_s_;
    }
  }
  // Made-up time; a supervisor still polling after 10 made-up minutes never ends.
  void pause() override {
    now_s_ += 0.02;
    if (now_s_ > 600.0) throw std::runtime_error("the supervisor still waits after 600 s");
  }
  double now_s() const override { return now_s_; }

  std::vector<std::string> started;
  std::vector<std::pair<std::string, int>> signals;
  std::set<std::string> deaf_to_sigterm;
  std::map<pid_t, double> ended_at_s;  // of the nodes ended by a signal

 private:
  pid_t newest_pid_of(const std::string& node) const {
    pid_t newest = 0;
    for (const auto& [pid, n] : node_of_) {
      if (n == node && pid > newest) newest = pid;
    }
    return newest;
  }
  std::vector<End> script_;
  std::deque<std::pair<pid_t, int>> pending_;
  std::map<pid_t, std::string> node_of_;
  pid_t next_pid_ = 100;
  double now_s_ = 0.0;
};

LaunchPlan plan_of(const std::vector<PlannedNode>& nodes) {
  LaunchPlan p;
  p.out = std::filesystem::temp_directory_path() / ("tecs-supervisor-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(p.out);
  p.nodes = nodes;
  return p;
}

// Nodes named by their binaries' first word: the script refers to them by it.
PlannedNode node(const std::string& name, NodePolicy policy = {}) { return {name, {name}, std::move(policy), false}; }
NodePolicy time_master() {
  NodePolicy p;
  p.time_master = true;
  return p;
}

int supervise(const LaunchPlan& plan, ScriptedProcesses& processes, int stop_signal_at_poll = -1) {
  LaunchOptions options;
  LaunchRecord record(plan, options);
  Supervisor supervisor(plan, processes, record);
  int polls = 0;
  return supervisor.run([&] { return stop_signal_at_poll >= 0 && polls++ >= stop_signal_at_poll ? SIGINT : 0; });
}

TEST(Supervisor, ARunThatEndsWellEndsWithStatusZero) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller"), node("crawler")});
  ScriptedProcesses p({{1.0, "plant", exited(0)}, {1.1, "reel-controller", exited(0)}, {1.1, "crawler", exited(0)}});
  EXPECT_EQ(supervise(plan, p), 0);
  EXPECT_EQ(p.started, (std::vector<std::string>{"plant", "reel-controller", "crawler"}));
  EXPECT_TRUE(p.signals.empty()) << "the others stopped on the final tick";
}

TEST(Supervisor, ADeadControllerEndsTheRunAndTheOthersAreStopped) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller"), node("crawler")});
  ScriptedProcesses p({{1.0, "reel-controller", killed(SIGKILL)}});
  EXPECT_EQ(supervise(plan, p), 1);
  ASSERT_EQ(p.signals.size(), 2u);
  for (const auto& [n, sig] : p.signals) EXPECT_EQ(sig, SIGTERM) << n;
}

TEST(Supervisor, ANodeThatMayBeRestartedIsUpToItsLimit) {
  NodePolicy twice;
  twice.respawns = 2;
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("crawler", twice)});
  ScriptedProcesses p(
      {{0.5, "crawler", killed(SIGKILL)}, {1.0, "crawler", killed(SIGKILL)}, {2.0, "plant", exited(0)}, {2.1, "crawler", exited(0)}});
  EXPECT_EQ(supervise(plan, p), 0);
  EXPECT_EQ(p.started, (std::vector<std::string>{"plant", "crawler", "crawler", "crawler"}));
}

TEST(Supervisor, PastItsLimitADeathEndsTheRun) {
  NodePolicy once;
  once.respawns = 1;
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("crawler", once)});
  ScriptedProcesses p({{0.5, "crawler", killed(SIGKILL)}, {1.0, "crawler", killed(SIGKILL)}});
  EXPECT_EQ(supervise(plan, p), 1);
  EXPECT_EQ(p.started.size(), 3u);
}

TEST(Supervisor, OneOfAStandbyPairMayDieWhileTheOtherRuns) {
  NodePolicy a, b;
  a.peers = {"reel-controller-standby"};
  b.peers = {"reel-controller"};
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller", a), node("reel-controller-standby", b)});
  ScriptedProcesses p({{0.5, "reel-controller", killed(SIGKILL)}, {2.0, "plant", exited(0)}, {2.1, "reel-controller-standby", exited(0)}});
  EXPECT_EQ(supervise(plan, p), 0);
  EXPECT_TRUE(p.signals.empty());
}

TEST(Supervisor, BothOfAPairDeadEndsTheRun) {
  NodePolicy a, b;
  a.peers = {"reel-controller-standby"};
  b.peers = {"reel-controller"};
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller", a), node("reel-controller-standby", b)});
  ScriptedProcesses p({{0.5, "reel-controller", killed(SIGKILL)}, {1.0, "reel-controller-standby", killed(SIGKILL)}});
  EXPECT_EQ(supervise(plan, p), 1);
}

TEST(Supervisor, APlantWhoseRecordingLostSamplesEndsTheLaunchAsLostData) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller")});
  ScriptedProcesses p({{1.0, "plant", exited(3)}, {1.1, "reel-controller", exited(0)}});
  EXPECT_EQ(supervise(plan, p), 3);
}

TEST(Supervisor, AStopSignalStopsEveryNodeAndExitsAsStopped) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller")});
  ScriptedProcesses p({});
  EXPECT_EQ(supervise(plan, p, 3), 2);
  EXPECT_EQ(p.signals.size(), 2u);
}

TEST(Supervisor, ALeftOutNodeIsNotStarted) {
  PlannedNode mine = node("reel-controller");
  mine.left_out = true;
  const LaunchPlan plan = plan_of({node("plant", time_master()), mine});
  ScriptedProcesses p({{1.0, "plant", exited(0)}});
  EXPECT_EQ(supervise(plan, p), 0);
  EXPECT_EQ(p.started, std::vector<std::string>{"plant"});
}

TEST(Supervisor, ANodeThatWillNotStopIsSentSigtermAfterTheGracePeriod) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller")});
  ScriptedProcesses p({{1.0, "plant", exited(0)}});  // the controller never stops by itself
  EXPECT_EQ(supervise(plan, p), 0) << "stopped (2) after SIGTERM is not a failure";
  ASSERT_EQ(p.signals.size(), 1u);
  EXPECT_EQ(p.signals[0].first, "reel-controller");
  EXPECT_GE(p.now_s(), 6.0) << "5 s of grace after the plant's end";
}

// A node stuck in its teardown does not heed SIGTERM: 5 s after it, it is killed, and the run,
// whose plant completed, fails (the launch ends, bounded, and says which node it had to kill).
TEST(Supervisor, ANodeDeafToSigtermIsKilledFiveSecondsAfterIt) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("reel-controller")});
  ScriptedProcesses p({{1.0, "plant", exited(0)}});
  p.deaf_to_sigterm = {"reel-controller"};
  EXPECT_EQ(supervise(plan, p), 1) << "a node that had to be killed fails the run";
  ASSERT_EQ(p.signals.size(), 2u);
  EXPECT_EQ(p.signals[0], std::make_pair(std::string("reel-controller"), SIGTERM));
  EXPECT_EQ(p.signals[1], std::make_pair(std::string("reel-controller"), SIGKILL));
  ASSERT_EQ(p.ended_at_s.size(), 1u);
  EXPECT_NEAR(p.ended_at_s.begin()->second, 1.0 + 5.0 + 5.0, 0.1) << "5 s of grace, SIGTERM, 5 s more, SIGKILL";
}

// A launch stopped by a signal whose node will not stop ends too: SIGTERM at once, again after
// the 10 s grace, then SIGKILL; the launch's status is still "stopped".
TEST(Supervisor, AStoppedLaunchEndsEvenWhenANodeWillNotStop) {
  const LaunchPlan plan = plan_of({node("plant", time_master()), node("crawler")});
  ScriptedProcesses p({});
  p.deaf_to_sigterm = {"crawler"};
  EXPECT_EQ(supervise(plan, p, 3), 2);
  ASSERT_FALSE(p.signals.empty());
  EXPECT_EQ(p.signals.back(), std::make_pair(std::string("crawler"), SIGKILL));
  EXPECT_LT(p.now_s(), 25.0);
}

}  // namespace
}  // namespace tecs::launch
