// Handovers with the recording on, as a user's launch has it by default: a live swap (at a named
// tick and at once), a failover to the standby, a restarted controller. Each launch ends with
// exit status 0 and its recording counts no lost sample on any topic: a tecs/HandoverRequest
// stamped with its tick is a request, not the one sample of a per-tick topic that lost the others.
#include <gtest/gtest.h>

#include <csignal>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "launch_helpers.hpp"
#include "process_helpers.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

// Every topic of the recording's account: none lost, and the run's total none.
void expect_nothing_lost(const fs::path& recording_json) {
  const nlohmann::json r = read_json(recording_json);
  EXPECT_EQ(r["lost"], 0) << r.dump(2);
  ASSERT_TRUE(r.contains("topics")) << r.dump(2);
  for (const auto& [topic, t] : r["topics"].items()) EXPECT_EQ(t.value("lost", -1), 0) << topic << ": " << t.dump();
}

// Two live swaps, the first at a named tick, the second at once: the launch records them and
// completes with nothing lost. (Started before the launch, on its domain and partition, as
// Handover.ALiveSwapAtNamedTicksIsBitIdenticalToItsTwin explains.)
TEST(RecordedHandover, ALiveSwapLosesNoSampleOfTheRecording) {
  const fs::path dir = fresh_dir("recorded_live_swap");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 5000.0);
  const std::string run = " --domain " + std::to_string(100 + getpid() % 50) + " --partition recorded-swap-" + std::to_string(getpid());
  Background to_passive(kTecs + " swap" + run + " --to passive --at-tick 20000 --timeout 120 --scenario " + scenario.string() + " --log " +
                            (dir / "passive.log").string(),
                        dir / "swap1.log");
  Background launcher(kTecs + " launch " + scenario.string() + run + " --out " + (dir / "stack").string(), dir / "launch.log");
  ASSERT_TRUE(to_passive.wait_for(120.0)) << read_text(dir / "swap1.log");
  EXPECT_EQ(to_passive.exit_code(), 0) << read_text(dir / "swap1.log");
  EXPECT_EQ(run_logged(kTecs + " swap" + run + " --to-source reel-controller --timeout 120", dir / "swap2.log", 150), 0)
      << read_text(dir / "swap2.log");
  ASSERT_TRUE(launcher.wait_for(120.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  expect_nothing_lost(dir / "stack/recording.json");
  EXPECT_EQ(read_json(dir / "stack/launch.json")["handovers"].size(), 2u);
}

// Launches a 3000 s crawl with `flag`, kills the reel controller past 200 rows and waits for the
// end: exit 0, nothing lost in the recording. Returns launch.json.
nlohmann::json launch_and_kill_the_controller(const fs::path& dir, const std::string& flag) {
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 3000.0);
  Background launcher(kTecs + " launch " + scenario.string() + " " + flag + " --out " + (dir / "stack").string(), dir / "launch.log");
  const auto launched = running(dir, 200);
  EXPECT_EQ(kill(launched["nodes"]["reel-controller"]["pid"].get<pid_t>(), SIGKILL), 0);
  EXPECT_TRUE(launcher.wait_for(120.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  expect_nothing_lost(dir / "stack/recording.json");
  return read_json(dir / "stack/launch.json");
}

// The active controller killed, its standby takes over: recorded, nothing lost.
TEST(RecordedHandover, AFailoverLosesNoSampleOfTheRecording) {
  const auto launched = launch_and_kill_the_controller(fresh_dir("recorded_failover"), "--standby reel-controller");
  ASSERT_FALSE(launched["handovers"].empty());
  EXPECT_EQ(launched["handovers"][0]["reason"], "failover");
}

// The controller killed and restarted by the launcher: recorded, nothing lost.
TEST(RecordedHandover, ARestartedControllerLosesNoSampleOfTheRecording) {
  EXPECT_EQ(launch_and_kill_the_controller(fresh_dir("recorded_respawn"), "--respawn reel-controller")["respawns"].size(), 1u);
}

}  // namespace
}  // namespace tecs::testing
