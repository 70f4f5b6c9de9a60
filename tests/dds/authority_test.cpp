// Who may drive the actuators (docs/dds.md, "Who may be applied"): a controller nobody named,
// answering every tick from tick 0 under its own source as the swap protocol says, is never
// applied, in lockstep or in real time, not even while the active controller is frozen
// (SIGSTOP) and misses ticks, or is gone; a declared standby still takes over. The intruder is our own
// reel controller under another source, running `none` (the guidance's feed-forward only), so
// a run that applied it would differ from the paper's.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "launch_helpers.hpp"
#include "process_helpers.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

// The run's domain and partition, given to the launch and to the intruder started before it.
std::string private_run(const std::string& name) {
  return " --domain " + std::to_string(100 + getpid() % 50) + " --partition authority-" + name + "-" + std::to_string(getpid());
}

// Our reel controller as someone else's: source `intruder`, controller none, answering from
// its first ticks (started before the stack, it joins as the stack starts).
Background intruder(const fs::path& dir, const fs::path& scenario, const std::string& run) {
  return Background((bin_dir() / "tecs-reel-controller").string() + " " + scenario.string() + run +
                        " --source intruder --controller none --log-level info",
                    dir / "intruder.log");
}

// Freezes the node (SIGSTOP) for freeze_s, then lets it go on.
void freeze(pid_t pid, double freeze_s) {
  ASSERT_EQ(kill(pid, SIGSTOP), 0);
  std::this_thread::sleep_for(std::chrono::duration<double>(freeze_s));
  ASSERT_EQ(kill(pid, SIGCONT), 0);
}

nlohmann::json source_of(const fs::path& dir, const std::string& source) {
  return read_json(dir / "stack/rate_group.json")["command_sources"][source];
}

// Lockstep, the active controller slowed: frozen for 1 s (under its 2 s lease) while the
// intruder answers the tick the plant waits on. A live controller is never failed over in
// lockstep; the run is the in-process twin's bit for bit, the intruder's commands counted,
// none taken.
TEST(Authority, InLockstepAnUnnamedSourceIsNeverAppliedWhileTheActiveOneIsSlow) {
  const fs::path dir = fresh_dir("authority_lockstep");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 1500.0);
  ASSERT_EQ(run_logged(kTecs + " run " + scenario.string() + " --quiet --out " + (dir / "twin").string(), dir / "twin.log"), 0);
  const std::string run = private_run("lockstep");
  Background other = intruder(dir, scenario, run);
  Background launcher(kTecs + " launch " + scenario.string() + run + " --no-record --out " + (dir / "stack").string(), dir / "launch.log");
  const auto launched = running(dir, 100);
  freeze(launched["nodes"]["reel-controller"]["pid"].get<pid_t>(), 1.0);
  ASSERT_TRUE(launcher.wait_for(120.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  EXPECT_TRUE(read_json(dir / "stack/launch.json")["handovers"].empty());
  EXPECT_TRUE(read_text(dir / "stack/timeseries.csv") == read_text(dir / "twin/timeseries.csv")) << "the intruder's commands were applied";
  const auto counted = source_of(dir, "intruder");
  // It joins as the stack starts (the plant waits for its own peers only): within the first
  // ticks, long before the freeze (after tick 1000); from then on kept in step, every tick.
  EXPECT_LT(counted["first_tick"].get<int>(), 1000) << counted.dump();
  EXPECT_EQ(counted["answers"].get<int>(), 15000 - counted["first_tick"].get<int>()) << "kept in step: it answered every tick";
  EXPECT_EQ(counted["taken"], 0);
  EXPECT_EQ(counted["named"], false);
  EXPECT_EQ(source_of(dir, "reel-controller")["taken"], 15000);
}

// Lockstep, the active controller gone: our own, started by hand (--without reel-controller,
// so that the launcher does not end the run when it dies), killed (SIGKILL; DDS reports its
// writer gone after the 2 s lease). With no standby the plant waits for a replacement, says
// that the intruder answers but is not failed over to, and the replacement started 3 s later
// (as a respawn: it takes the tick the plant waits on from the sensors' history) finishes it.
TEST(Authority, InLockstepAGoneControllerIsWaitedForNotFailedOverToAnUnnamedSource) {
  const fs::path dir = fresh_dir("authority_gone");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 1500.0);
  const std::string run = private_run("gone");
  const std::string controller = (bin_dir() / "tecs-reel-controller").string() + " " + scenario.string() + run;
  Background other = intruder(dir, scenario, run);
  std::optional<Background> active(std::in_place, controller, dir / "active.log");
  Background launcher(
      kTecs + " launch " + scenario.string() + run + " --without reel-controller --no-record --out " + (dir / "stack").string(),
      dir / "launch.log");
  running(dir, 100);
  ASSERT_EQ(kill(active->pid(), SIGKILL), 0);
  active.reset();
  std::this_thread::sleep_for(std::chrono::seconds(3));
  Background replacement(controller, dir / "replacement.log");
  ASSERT_TRUE(launcher.wait_for(120.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  const std::string plant_log = read_text(dir / "stack/logs/plant.log");
  EXPECT_TRUE(read_json(dir / "stack/launch.json")["handovers"].empty()) << plant_log;
  // Said only when the active writer is gone and no standby answers: the failover not made.
  EXPECT_NE(plant_log.find("intruder answers, but nobody named it"), std::string::npos) << plant_log;
  EXPECT_EQ(source_of(dir, "intruder")["taken"], 0);
  EXPECT_EQ(source_of(dir, "reel-controller")["taken"], 15000);
}

// Real time at 100 Hz: the active controller frozen for 0.5 s (50 ticks, twenty-five times
// --failover-ticks) while the intruder answers every tick in time: the plant holds the last
// command through them and never applies the intruder's.
TEST(Authority, InRealTimeAnUnnamedSourceIsNeverAppliedWhileTheActiveOneMissesTicks) {
  const fs::path dir = fresh_dir("authority_realtime");
  const fs::path scenario = station_keeping_at_100_hz(dir, 4.0);
  const std::string run = private_run("realtime");
  Background other = intruder(dir, scenario, run);
  Background launcher(kTecs + " launch " + scenario.string() + run + " --mode realtime --no-record --out " + (dir / "stack").string(),
                      dir / "launch.log");
  const auto launched = running(dir, 100);
  freeze(launched["nodes"]["reel-controller"]["pid"].get<pid_t>(), 0.5);
  ASSERT_TRUE(launcher.wait_for(60.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  const std::string plant_log = read_text(dir / "stack/logs/plant.log");
  EXPECT_TRUE(read_json(dir / "stack/launch.json")["handovers"].empty()) << plant_log;
  EXPECT_NE(plant_log.find("intruder answers, but nobody named it"), std::string::npos) << plant_log;
  const auto rg = read_json(dir / "stack/rate_group.json");
  EXPECT_GE(rg["held_commands"].get<int>(), 25) << "the frozen ticks were not held";
  const auto counted = source_of(dir, "intruder");
  EXPECT_GT(counted["answers"].get<int>(), 300) << counted.dump();
  EXPECT_EQ(counted["taken"], 0);
  EXPECT_EQ(source_of(dir, "reel-controller")["taken"].get<int>() + rg["held_commands"].get<int>(), 400) << rg.dump(2);
}

// The same freeze with a declared standby: the standby takes over (a failover), the intruder
// still never.
TEST(Authority, InRealTimeADeclaredStandbyStillTakesOver) {
  const fs::path dir = fresh_dir("authority_standby");
  const fs::path scenario = station_keeping_at_100_hz(dir, 4.0);
  const std::string run = private_run("standby");
  Background other = intruder(dir, scenario, run);
  Background launcher(kTecs + " launch " + scenario.string() + run + " --mode realtime --standby reel-controller --no-record --out " +
                          (dir / "stack").string(),
                      dir / "launch.log");
  const auto launched = running(dir, 100);
  freeze(launched["nodes"]["reel-controller"]["pid"].get<pid_t>(), 0.5);
  ASSERT_TRUE(launcher.wait_for(60.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  const auto handovers = read_json(dir / "stack/launch.json")["handovers"];
  ASSERT_EQ(handovers.size(), 1u) << handovers.dump();
  EXPECT_EQ(handovers[0]["to"], "reel-controller-standby");
  EXPECT_EQ(handovers[0]["reason"], "failover");
  EXPECT_EQ(source_of(dir, "intruder")["taken"], 0);
  EXPECT_GT(source_of(dir, "reel-controller-standby")["taken"].get<int>(), 0);
}

// tecs swap --to-source for the source already applied: for the next tick it says so at once
// (exit 0, no request sent); for a later tick the plant answers the request when it falls due
// (no handover either way).
TEST(Authority, ASwapToTheSourceAlreadyAppliedAnswersSo) {
  const fs::path dir = fresh_dir("authority_already");
  const fs::path scenario = station_keeping_at_100_hz(dir, 8.0);
  const std::string run = private_run("already");
  Background launcher(kTecs + " launch " + scenario.string() + run + " --mode realtime --no-record --out " + (dir / "stack").string(),
                      dir / "launch.log");
  EXPECT_EQ(run_logged(kTecs + " swap" + run + " --to-source reel-controller --timeout 30", dir / "now.log", 60), 0)
      << read_text(dir / "now.log");
  EXPECT_NE(read_text(dir / "now.log").find("already applied: the plant applies reel-controller since tick 0 (start)"), std::string::npos)
      << read_text(dir / "now.log");
  EXPECT_EQ(run_logged(kTecs + " swap" + run + " --to-source reel-controller --at-tick 700 --timeout 30", dir / "later.log", 60), 0)
      << read_text(dir / "later.log");
  EXPECT_NE(read_text(dir / "later.log").find("the plant applies reel-controller from tick 700"), std::string::npos)
      << read_text(dir / "later.log");
  ASSERT_TRUE(launcher.wait_for(60.0)) << read_text(dir / "launch.log");
  EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  EXPECT_TRUE(read_json(dir / "stack/launch.json")["handovers"].empty());
}

// The command line `tecs launch --without reel-controller` prints on stdout (the default log
// level, stderr no terminal), once it is printed.
std::string printed_line(const fs::path& log) {
  std::string line;
  EXPECT_TRUE(eventually(
      [&] {
        const std::string out = read_text(log);
        const auto at = out.find("e.g.\n  ");
        if (at == std::string::npos || out.find('\n', at + 7) == std::string::npos) return false;
        line = out.substr(at + 7, out.find('\n', at + 7) - at - 7);
        return true;
      },
      30.0))
      << read_text(log);
  return line;
}

// --without reel-controller: the line printed, run as it is, completes the run; the same line
// with another source makes the plant say which source it must write, naming the one it got.
TEST(Authority, TheLinePrintedForALeftOutControllerCompletesTheRunAndAnotherSourceIsNamed) {
  const fs::path dir = fresh_dir("authority_without");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 1500.0);
  const std::string quiet = "env -u SPDLOG_LEVEL ";
  {
    Background launcher(
        quiet + kTecs + " launch " + scenario.string() + " --without reel-controller --no-record --out " + (dir / "stack").string(),
        dir / "launch.log");
    const std::string line = printed_line(dir / "launch.log");
    ASSERT_FALSE(line.empty());
    EXPECT_NE(line.find(" --source reel-controller"), std::string::npos) << line;
    EXPECT_EQ(run_logged(line, dir / "mine.log", 120), 0) << read_text(dir / "mine.log");
    ASSERT_TRUE(launcher.wait_for(60.0)) << read_text(dir / "launch.log");
    EXPECT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  }
  Background launcher(quiet + kTecs + " launch " + scenario.string() + " --without reel-controller --peer-timeout 3 --no-record --out " +
                          (dir / "wrong").string(),
                      dir / "wrong.log");
  std::string line = printed_line(dir / "wrong.log");
  ASSERT_NE(line.find("--source reel-controller"), std::string::npos) << line;
  line.replace(line.find("--source reel-controller"), 24, "--source mine");
  Background mine(line, dir / "mine_wrong.log");
  ASSERT_TRUE(launcher.wait_for(60.0)) << read_text(dir / "wrong.log");
  EXPECT_EQ(launcher.exit_code(), 1) << read_text(dir / "wrong.log");
  EXPECT_NE(read_text(dir / "wrong.log")
                .find("this tick's commands came from mine only, not the source applied (reel-controller): a controller of your own must "
                      "write tecs/ActuatorCommand with source \"reel-controller\""),
            std::string::npos)
      << read_text(dir / "wrong.log");
}

}  // namespace
}  // namespace tecs::testing
