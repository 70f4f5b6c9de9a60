// The system's processes as the supervisor sees them (launch/supervisor.hpp PosixProcesses),
// beside another thread of the launcher that runs short commands and waits for them (a run's
// hosts cut and mend their links with `ip netns exec ... iptables` during the run): the
// supervisor reaps only the nodes it started, so that thread always gets its own children back.
// It once reaped any child (waitpid -1), and the other thread then waited for ever for an
// `iptables` that was gone: a launch that never ended (a CI run timed out on it).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>
#include <vector>

#include "tecs/launch/spawn.hpp"
#include "tecs/launch/supervisor.hpp"

namespace tecs::launch {
namespace {

TEST(PosixProcesses, ReapsOnlyTheNodesItStartedWhileAnotherThreadRunsCommands) {
  constexpr int kCommands = 300;
  std::atomic<int> ran{0};
  std::atomic<bool> failed{false};
  // Detached: were its wait to hang, the test would still end (and fail below).
  std::thread([&] {
    for (int i = 0; i < kCommands; ++i) {
      try {
        if (run_to_end({"/bin/true"}) != 0) failed = true;
      } catch (const std::exception&) {
        failed = true;
      }
      ++ran;
    }
  }).detach();

  PosixProcesses processes(false);
  const pid_t node = processes.start({"/bin/sleep", "0.5"});
  std::optional<std::pair<pid_t, int>> ended;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while ((ran < kCommands || !ended) && std::chrono::steady_clock::now() < deadline) {
    if (auto r = processes.reap()) {
      EXPECT_EQ(r->first, node) << "reaped a child the supervisor did not start";
      ended = r;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_TRUE(ended) << "the node was never reaped";
  EXPECT_EQ(ended->second, 0) << "sleep's wait status";
  EXPECT_EQ(ran.load(), kCommands) << "the other thread's commands did not all end within 60 s";
  EXPECT_FALSE(failed) << "a command's wait failed";
}

}  // namespace
}  // namespace tecs::launch
