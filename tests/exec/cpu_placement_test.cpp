// CPU placement of the nodes: `tecs launch --pin` / `--cpu NODE=CPUS` (node_placement) and a
// node's own `--cpus` (run_on_cpus). The launch itself, pinned, is in stack_test.
#include <gtest/gtest.h>

#include <sched.h>

#include <stdexcept>
#include <thread>

#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/real_time_priority.hpp"
#include "tecs/launch/node_placement.hpp"

namespace tecs::testing {
namespace {

using Placement = std::map<std::string, std::string>;

TEST(NodePlacement, NothingAskedLeavesEveryNodeToTheOs) { EXPECT_TRUE(launch::node_placement(false, {}, {0, 1}).empty()); }

// Two CPUs: the plant and the recorder on the last one, the controller and the planner on the
// other, the planner yielding to the controller (SCHED_BATCH) there.
TEST(NodePlacement, PinOnTwoCpus) {
  EXPECT_EQ(launch::node_placement(true, {}, {0, 1}),
            (Placement{{"plant", "1"}, {"crawler", "0"}, {"reel-controller", "0"}, {"recorder", "1"}}));
  EXPECT_TRUE(launch::runs_in_background(true, "crawler"));
  for (const char* node : {"plant", "reel-controller", "recorder"}) EXPECT_FALSE(launch::runs_in_background(true, node)) << node;
  EXPECT_FALSE(launch::runs_in_background(false, "crawler"));
}

// The CPUs the launcher may use, not 0..n-1: a launcher restricted to CPUs 2, 5 and 7.
TEST(NodePlacement, PinUsesTheLastTwoCpusTheLauncherMayUse) {
  EXPECT_EQ(launch::node_placement(true, {}, {2, 5, 7}),
            (Placement{{"plant", "7"}, {"crawler", "5"}, {"reel-controller", "5"}, {"recorder", "7"}}));
}

TEST(NodePlacement, PinOnOneCpuPutsEverythingThere) {
  EXPECT_EQ(launch::node_placement(true, {}, {3}),
            (Placement{{"plant", "3"}, {"crawler", "3"}, {"reel-controller", "3"}, {"recorder", "3"}}));
}

TEST(NodePlacement, CpuOptionsOverridePin) {
  const auto p = launch::node_placement(true, {"recorder=0,1", "plant=0"}, {0, 1});
  EXPECT_EQ(p.at("recorder"), "0,1");
  EXPECT_EQ(p.at("plant"), "0");
  EXPECT_EQ(p.at("crawler"), "0");
  EXPECT_EQ(launch::node_placement(false, {"crawler=1"}, {0, 1}), (Placement{{"crawler", "1"}}));
}

TEST(NodePlacement, BadEntriesAreNamed) {
  for (const char* bad : {"planner=1", "plant", "plant=", "plant=a", "plant=0,,1", "plant=1,", "plant=-1"}) {
    try {
      launch::node_placement(false, {bad}, {0, 1});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--cpu ") + bad), std::string::npos) << e.what();
    }
  }
}

// The process really runs where it asked; a CPU it may not use is refused, naming the ones it may.
TEST(RunOnCpus, RestrictsTheProcessAndNamesWhatIsAllowed) {
  const std::vector<int> before = exec::available_cpus();
  ASSERT_FALSE(before.empty());
  exec::run_on_cpus({before.back()});
  EXPECT_EQ(exec::available_cpus(), std::vector<int>{before.back()});
  try {
    exec::run_on_cpus({before.back() + 1}, "--cpus");
    ADD_FAILURE() << "CPU " << before.back() + 1 << " was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--cpus: CPU " + std::to_string(before.back() + 1) + " is not available"), std::string::npos)
        << e.what();
  }
  // Back to where the test started (the process may use all of them again).
  cpu_set_t all;
  CPU_ZERO(&all);
  for (int c : before) CPU_SET(c, &all);
  ASSERT_EQ(sched_setaffinity(0, sizeof all, &all), 0);
  EXPECT_EQ(exec::available_cpus(), before);
  exec::run_on_cpus({});  // none asked: nothing changes
  EXPECT_EQ(exec::available_cpus(), before);
}

// --sched-batch: the process under SCHED_BATCH, and a thread it starts after (as DDS's) too; off,
// nothing changes. Any process may go from SCHED_OTHER to SCHED_BATCH and back.
TEST(RunInBackground, PutsTheProcessAndItsLaterThreadsUnderSchedBatch) {
  ASSERT_EQ(sched_getscheduler(0), SCHED_OTHER);
  exec::run_in_background(false);
  EXPECT_EQ(sched_getscheduler(0), SCHED_OTHER);
  EXPECT_FALSE(exec::announced_background());
  exec::run_in_background(true);
  EXPECT_EQ(sched_getscheduler(0), SCHED_BATCH);
  EXPECT_EQ(exec::scheduling_of_this_thread(), "SCHED_BATCH");
  EXPECT_TRUE(exec::announced_background());
  int started_thread_policy = -1;
  std::thread([&] { started_thread_policy = sched_getscheduler(0); }).join();
  EXPECT_EQ(started_thread_policy, SCHED_BATCH);
  sched_param p{};
  ASSERT_EQ(sched_setscheduler(0, SCHED_OTHER, &p), 0);
}

}  // namespace
}  // namespace tecs::testing
