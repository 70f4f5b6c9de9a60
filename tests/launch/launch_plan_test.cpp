// A launch is a plan made before anything starts (launch/launch_plan.hpp): its nodes, their
// command lines, their policies, checked here without starting a process.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "tecs/launch/launch_plan.hpp"
#include "tree_paths.hpp"

namespace tecs::launch {
namespace {

LaunchContext context() {
  LaunchContext c;
  c.bin_dir = "/opt/tecs/bin";
  c.run_id = 4242;
  c.host_tag = "77";
  c.available_cpus = {0, 1};
  return c;
}

LaunchOptions crawl() {
  LaunchOptions o;
  o.scenario = (testing::source_dir() / "scenarios/crawl_1km_to_5km.yaml").string();
  o.out = "/tmp/tecs-plan-test";
  return o;
}

std::vector<std::string> names_of(const LaunchPlan& p) {
  std::vector<std::string> n;
  for (const auto& node : p.nodes) n.push_back(node.name);
  return n;
}

// The value after `option` in a command line ("" when it is not there).
std::string value_of(const std::vector<std::string>& argv, const std::string& option) {
  const auto it = std::find(argv.begin(), argv.end(), option);
  return it == argv.end() || it + 1 == argv.end() ? std::string() : *(it + 1);
}
bool has(const std::vector<std::string>& argv, const std::string& word) { return std::find(argv.begin(), argv.end(), word) != argv.end(); }

TEST(LaunchPlan, TheCrawlRunsPlantControllerAndPlannerRecordedByThePlant) {
  const LaunchPlan p = plan_launch(crawl(), context());
  EXPECT_EQ(names_of(p), (std::vector<std::string>{"plant", "reel-controller", "crawler"}));
  EXPECT_TRUE(p.plant_records);
  EXPECT_FALSE(p.recorder_process);
  const auto& plant = p.nodes[0].argv;
  EXPECT_EQ(plant[0], "/opt/tecs/bin/tecs-plant");
  EXPECT_EQ(value_of(plant, "--domain"), std::to_string(p.domain));
  EXPECT_EQ(value_of(plant, "--partition"), "tecs-77-4242");
  EXPECT_EQ(value_of(plant, "--mode"), "lockstep");
  EXPECT_EQ(value_of(plant, "--expect-peers"), "3") << "the controller, the planner and the recording";
  EXPECT_EQ(value_of(plant, "--record"), "/tmp/tecs-plan-test/recording.mcap");
  EXPECT_EQ(value_of(p.nodes[2].argv, "--state-file"), "/tmp/tecs-plan-test/state/crawler.state");
  EXPECT_TRUE(p.nodes[0].policy.time_master);
  EXPECT_FALSE(p.nodes[1].policy.time_master);
  EXPECT_EQ(p.nodes[1].policy.respawns, 0);
}

TEST(LaunchPlan, EveryNodeJoinsTheSameRunAndLogsToItsOwnFile) {
  const LaunchPlan p = plan_launch(crawl(), context());
  for (const auto& n : p.nodes) {
    EXPECT_EQ(value_of(n.argv, "--domain"), std::to_string(p.domain)) << n.name;
    EXPECT_EQ(value_of(n.argv, "--partition"), p.partition) << n.name;
    EXPECT_EQ(value_of(n.argv, "--log-file"), "/tmp/tecs-plan-test/logs/" + n.name + ".log") << n.name;
    EXPECT_EQ(value_of(n.argv, "--health-report"), "/tmp/tecs-plan-test/rate_groups/" + n.name + ".json") << n.name;
  }
}

TEST(LaunchPlan, AStandbyIsStartedAndEachOfThePairBacksTheOther) {
  LaunchOptions o = crawl();
  o.standby = {"reel-controller"};
  const LaunchPlan p = plan_launch(o, context());
  EXPECT_EQ(names_of(p), (std::vector<std::string>{"plant", "reel-controller", "reel-controller-standby", "crawler"}));
  EXPECT_TRUE(has(p.nodes[2].argv, "--standby"));
  EXPECT_EQ(p.nodes[2].argv[0], "/opt/tecs/bin/tecs-reel-controller");
  EXPECT_EQ(p.nodes[1].policy.peers, std::vector<std::string>{"reel-controller-standby"});
  EXPECT_EQ(p.nodes[2].policy.peers, std::vector<std::string>{"reel-controller"});
  EXPECT_EQ(value_of(p.nodes[0].argv, "--standby-source"), "reel-controller-standby");
  EXPECT_EQ(value_of(p.nodes[0].argv, "--expect-peers"), "4");
}

TEST(LaunchPlan, ASwapStartsItsControllerFromItsTickAndThePlantHandsOverThen) {
  LaunchOptions o = crawl();
  o.swaps = {"500:passive"};
  const LaunchPlan p = plan_launch(o, context());
  EXPECT_EQ(names_of(p), (std::vector<std::string>{"plant", "reel-controller", "reel-controller-passive", "crawler"}));
  const auto& swapped = p.nodes[2].argv;
  EXPECT_EQ(value_of(swapped, "--controller"), "passive");
  EXPECT_EQ(value_of(swapped, "--source"), "reel-controller-passive");
  EXPECT_EQ(value_of(swapped, "--from-tick"), "500");
  EXPECT_EQ(value_of(p.nodes[0].argv, "--handover"), "500:reel-controller-passive");
}

TEST(LaunchPlan, ALeftOutNodeIsPlannedButNotStartedAndTheRecorderIsAProcessWithoutThePlant) {
  LaunchOptions o = crawl();
  o.without = {"plant"};
  const LaunchPlan p = plan_launch(o, context());
  ASSERT_NE(p.find("plant"), nullptr);
  EXPECT_TRUE(p.left_out("plant"));
  EXPECT_FALSE(p.left_out("reel-controller"));
  EXPECT_FALSE(p.plant_records);
  EXPECT_TRUE(p.recorder_process);
  ASSERT_NE(p.find("recorder"), nullptr);
  EXPECT_EQ(value_of(p.find("recorder")->argv, "--wait-for"), "tecs/ActuatorCommand=1");
}

TEST(LaunchPlan, PinPlacesTheNodesAndRunsThePlannerInBackground) {
  LaunchOptions o = crawl();
  o.pin = true;
  const LaunchPlan p = plan_launch(o, context());
  EXPECT_EQ(value_of(p.find("plant")->argv, "--cpus"), "1");
  EXPECT_EQ(value_of(p.find("plant")->argv, "--record-cpus"), "1");
  EXPECT_EQ(value_of(p.find("reel-controller")->argv, "--cpus"), "0");
  EXPECT_TRUE(has(p.find("crawler")->argv, "--sched-batch"));
  EXPECT_FALSE(has(p.find("reel-controller")->argv, "--sched-batch"));
}

TEST(LaunchPlan, RespawnIsAPolicyOfTheNodesThatMayBeRestarted) {
  LaunchOptions o = crawl();
  o.respawn = {"crawler=2", "reel-controller"};
  const LaunchPlan p = plan_launch(o, context());
  EXPECT_EQ(p.find("crawler")->policy.respawns, 2);
  EXPECT_EQ(p.find("reel-controller")->policy.respawns, 3);
  EXPECT_EQ(p.find("plant")->policy.respawns, 0);
}

TEST(LaunchPlan, BadOptionsAreRefusedBeforeAnythingStarts) {
  auto refused = [](const LaunchOptions& o, const std::string& says) {
    try {
      plan_launch(o, context());
      ADD_FAILURE() << "taken: " << says;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  LaunchOptions o = crawl();
  o.without = {"planner"};
  refused(o, "--without planner: no such node");
  o = crawl();
  o.respawn = {"plant"};
  refused(o, "--respawn plant: only reel-controller and crawler are restarted");
  o = crawl();
  o.respawn = {"crawler=0"};
  refused(o, "--respawn crawler=0: expected NODE or NODE=N with N >= 1");
  o = crawl();
  o.rt_priority = 20;
  refused(o, "--rt-priority is for --mode realtime");
  o = crawl();
  o.standby = {"crawler"};
  refused(o, "--standby crawler: only the reel-controller has a hot standby");
  o = crawl();
  o.swaps = {"30000:"};
  refused(o, "--swap 30000:: expected TICK:CONTROLLER");
  o = crawl();
  o.cpu = {"plant=a"};
  refused(o, "--cpu plant=a: expected NODE=CPUS");
}

TEST(LaunchPlan, TheDomainAndPartitionAskedForAreTheRuns) {
  LaunchOptions o = crawl();
  o.domain = 61;
  o.partition = "swp";
  const LaunchPlan p = plan_launch(o, context());
  EXPECT_EQ(p.domain, 61u);
  EXPECT_EQ(p.partition, "swp");
}

}  // namespace
}  // namespace tecs::launch
