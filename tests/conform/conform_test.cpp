// tecs conform over DDS (docs/dds.md, "Checking a node you bring"): our reel controller passes
// every check; one broken on purpose fails on exactly its check; no node at all is exit 2.
// Each node and its check on a domain and partition of their own.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "../dds/process_helpers.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

// (Its JSON member's move is not declared noexcept, so clang-tidy sees a throw from the
// implicit members of a plain test value: nothing here can throw.)
struct Checked {  // NOLINT(bugprone-exception-escape)
  int status = -1;
  nlohmann::json report;
  std::string log;
};

// tecs conform against `node` (a command line, or empty: none), 1000 ticks of the crawl's
// scenario; the node's peer timeout 1 s (a missing input is held after it).
Checked conform_against(const std::string& name, const std::string& node, const std::string& extra = "") {
  const fs::path dir = fresh_dir("conform_" + name);
  const fs::path scenario = tecs::testing::source_dir() / "scenarios" / "crawl_1km_to_5km.yaml";
  const std::string run =
      " --domain " + std::to_string(60 + getpid() % 40) + " --partition conform-" + name + "-" + std::to_string(getpid());
  std::optional<Background> started;
  if (!node.empty()) started.emplace(node + " " + scenario.string() + run + " --peer-timeout 1", dir / "node.log");
  Checked c;
  c.status = run_logged(kTecs + " conform " + scenario.string() + " --node reel-controller" + run + " --ticks 1000 --node-peer-timeout 1 " +
                            extra + " --report " + (dir / "conform.json").string(),
                        dir / "conform.log", 180);
  c.log = read_text(dir / "conform.log");
  if (fs::exists(dir / "conform.json")) c.report = nlohmann::json::parse(read_text(dir / "conform.json"));
  if (started) {
    EXPECT_TRUE(started->wait_for(20.0)) << "the node did not stop on final_tick";
  }
  return c;
}

// The checks that failed, by name.
std::vector<std::string> failed(const Checked& c) {
  std::vector<std::string> names;
  for (const auto& check : c.report["checks"]) {
    if (check["verdict"] == "FAIL") names.push_back(check["check"]);
  }
  return names;
}

TEST(Conform, OurReelControllerPassesEveryCheck) {
  const Checked c = conform_against("ours", (bin_dir() / "tecs-reel-controller").string());
  EXPECT_EQ(c.status, 0) << c.log;
  ASSERT_EQ(c.report["checks"].size(), 8u) << c.log;
  for (const auto& check : c.report["checks"]) EXPECT_EQ(check["verdict"], "PASS") << check.dump();
  EXPECT_NE(c.log.find("PASS answers: 996 of 996 ticks without a fault answered once"), std::string::npos) << c.log;
  RecordProperty("conform_wall_s_1000_ticks", std::to_string(c.report["wall_s"].get<double>()));
}

TEST(Conform, AControllerThatTurnsANaNIntoACommandFailsOnThatCheckAlone) {
  const Checked c = conform_against("nan", (bin_dir() / "tecs-broken-reel-controller").string() + " --fault nan-through");
  EXPECT_EQ(c.status, 1) << c.log;
  EXPECT_EQ(failed(c), std::vector<std::string>{"nan_input_held"}) << c.log;
  EXPECT_NE(c.log.find("FAIL nan_input_held: tick 250: a rate that is not finite"), std::string::npos) << c.log;
}

TEST(Conform, AControllerThatAnswersATickLateFailsOnTheAnswerTimeAlone) {
  const Checked c = conform_against("late", (bin_dir() / "tecs-broken-reel-controller").string() + " --fault late-once");
  EXPECT_EQ(c.status, 1) << c.log;
  EXPECT_EQ(failed(c), std::vector<std::string>{"answer_time"}) << c.log;
  EXPECT_NE(c.log.find("FAIL answer_time: 1 tick not answered within the peer timeout (1 s), the first tick 10 (0 never answered)"),
            std::string::npos)
      << c.log;
}

TEST(Conform, NoNodeOnTheDomainIsExitTwoNamingWhatDidNotMatch) {
  const Checked c = conform_against("none", "", "--match-timeout 2");
  EXPECT_EQ(c.status, 2) << c.log;
  EXPECT_NE(c.log.find("FAIL endpoints: not matched within 2 s: a tecs/SensorFrame reader, a tecs/Guidance reader, a tecs/ActuatorCommand "
                       "writer,"),
            std::string::npos)
      << c.log;
}

}  // namespace
}  // namespace tecs::testing
