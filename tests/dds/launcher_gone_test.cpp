// A launcher killed (SIGKILL) while its run goes on: its nodes notice (exec/launcher_watch.hpp:
// SIGTERM from the kernel when their parent dies) and end the run at a tick boundary, every
// file valid, instead of flying the scenario unsupervised; with --detach they run on. This test
// process takes the orphaned nodes in (PR_SET_CHILD_SUBREAPER) to see how each ended.
#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <string>
#include <vector>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "process_helpers.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_text(p)); }

// Every node's name and pid from launch.json, once the run has written more than 20 rows.
std::map<std::string, pid_t> running_nodes(const fs::path& stack) {
  const fs::path csv = stack / "timeseries.csv";
  EXPECT_TRUE(eventually([&] { return fs::exists(stack / "launch.json") && fs::exists(csv) && line_count(csv) > 20; }, 60.0));
  std::map<std::string, pid_t> pids;
  const nlohmann::json launched = read_json(stack / "launch.json");
  for (const auto& [node, n] : launched["nodes"].items()) pids[node] = n["pid"].get<pid_t>();
  return pids;
}

// Waits (bounded) for an orphaned node this process has taken in; its wait status, or -1.
int reap(pid_t pid, double timeout_s) {
  int status = 0;
  const bool done = eventually([&] { return waitpid(pid, &status, WNOHANG) == pid; }, timeout_s);
  return done ? status : -1;
}

TEST(LauncherGone, ItsNodesEndTheRunAtATickBoundaryWithEveryFileValid) {
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const fs::path dir = fresh_dir("launcher_gone");
  const fs::path scenario = scenario_copy(dir, "station_keeping.yaml", 112300.0);
  Background launcher(kTecs + " launch " + scenario.string() + " --out " + (dir / "stack").string(), dir / "launch.log");
  const std::map<std::string, pid_t> nodes = running_nodes(dir / "stack");
  ASSERT_EQ(nodes.size(), 3u) << "the plant, the reel controller and the crawler planner";
  ASSERT_EQ(kill(launcher.pid(), SIGKILL), 0);
  ASSERT_TRUE(launcher.wait_for(10.0));
  for (const auto& [node, pid] : nodes) {
    const int status = reap(pid, 30.0);
    ASSERT_NE(status, -1) << node << " still runs 30 s after its launcher was killed";
    ASSERT_TRUE(WIFEXITED(status)) << node << " was killed by a signal, status " << status;
    // The plant ends the run (interrupted, exit 2); a peer that sees that end first follows it
    // and exits 0, one that takes its own SIGTERM first exits 2: both are clean ends.
    if (node == "plant")
      EXPECT_EQ(WEXITSTATUS(status), 2) << "the plant ends the run as interrupted";
    else
      EXPECT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 2) << node << " exited " << WEXITSTATUS(status);
  }
  const fs::path csv = dir / "stack/timeseries.csv";
  EXPECT_EQ(read_text(csv).back(), '\n') << "the last row is cut";
  EXPECT_NE(read_json(dir / "stack/summary.json")["status"].get<std::string>().find("interrupted at tick"), std::string::npos);
  EXPECT_NO_THROW(read_json(dir / "stack/recording.json")) << "the recording's account is written whole";
}

TEST(LauncherGone, DetachedNodesRunOn) {
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const fs::path dir = fresh_dir("launcher_gone_detached");
  const fs::path scenario = scenario_copy(dir, "station_keeping.yaml", 112300.0);
  Background launcher(kTecs + " launch " + scenario.string() + " --detach --no-record --out " + (dir / "stack").string(),
                      dir / "launch.log");
  const std::map<std::string, pid_t> nodes = running_nodes(dir / "stack");
  ASSERT_EQ(kill(launcher.pid(), SIGKILL), 0);
  ASSERT_TRUE(launcher.wait_for(10.0));
  const std::size_t rows = line_count(dir / "stack/timeseries.csv");
  EXPECT_TRUE(eventually([&] { return line_count(dir / "stack/timeseries.csv") > rows + 10; }, 30.0)) << "the run goes on";
  for (const auto& [node, pid] : nodes) EXPECT_EQ(kill(pid, SIGTERM), 0) << node << " ended with its launcher";
  for (const auto& [node, pid] : nodes) EXPECT_NE(reap(pid, 30.0), -1) << node;
}

}  // namespace
}  // namespace tecs::testing
