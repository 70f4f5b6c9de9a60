// The node contract over DDS (docs/architecture.md, docs/dds.md): the planner's guidance flows
// straight to the reel controller, which owns every actuator command; a node never turns a bad
// or missing input into a command, it holds the last one, counts it and says which topic and
// tick. Here the test itself is the crawler planner (`tecs launch --without crawler`): it
// answers every tecs/SensorFrame k with the tecs/Guidance of tick k+1, and spoils one on
// purpose.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "process_helpers.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/data_listener.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_text(p)); }

struct AppliedCommand {
  int origin = -1;
  std::vector<double> reel_rate_m_per_s;
  double crawler_rate_m_per_s = 0.0;
  std::string source;
};

// The planner the test plays: zero feed-forward for every tick, except spoil(tick, guidance).
// Watches the actuator commands the plant gets, until the run's end.
struct TestPlanner {
  std::map<std::int64_t, AppliedCommand> commands;
  std::int64_t frames = 0;

  template <typename Spoil>
  void run(const nlohmann::json& launch, std::size_t segments, std::int64_t period_ns, Spoil spoil, double timeout_s) {
    dds::Domain domain(launch["domain"].get<std::uint32_t>(), dds::default_config_xml(), launch["partition"].get<std::string>());
    dds::Reader<tecs_msg_ActuatorCommand> command_reader(domain);
    dds::Reader<tecs_msg_RunControl> run_control(domain);
    dds::Writer<tecs_msg_Guidance> guidance_writer(domain);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    // As a planner must (docs/dds.md): the frame reader, which the plant waits for, only once
    // the guidance has its reader, so that the first guidance is not lost.
    while (guidance_writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    dds::Reader<tecs_msg_SensorFrame> frame_reader(domain);
    // Every command as it is delivered (the reader keeps only the newest).
    std::mutex lock;
    dds::DataListener listener(
        command_reader.handle(),
        [&] {
          std::lock_guard<std::mutex> hold(lock);
          command_reader.take([&](const tecs_msg_ActuatorCommand& c) {
            AppliedCommand& a = commands[c.stamp.tick];
            a.origin = static_cast<int>(c.origin);
            a.reel_rate_m_per_s.assign(c.reel_rate_m_per_s._buffer, c.reel_rate_m_per_s._buffer + c.reel_rate_m_per_s._length);
            a.crawler_rate_m_per_s = c.crawler_rate_m_per_s;
            a.source = c.source ? c.source : "";
          });
        },
        [](const std::string& what) { ADD_FAILURE() << what; });
    bool over = false;
    while (!over && std::chrono::steady_clock::now() < deadline) {
      frame_reader.take([&](const tecs_msg_SensorFrame& f) {
        ++frames;
        core::Guidance g;
        g.tick = f.stamp.tick + 1;
        g.planned_from_tick = f.stamp.tick;
        g.reel_feedforward_m_per_s.assign(segments, 0.0);
        if (spoil(g)) dds::write_guidance(guidance_writer, g, g.tick * period_ns);
      });
      run_control.take([&](const tecs_msg_RunControl& r) { over = over || r.final_tick; });
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
};

const nlohmann::json& node_report(const nlohmann::json& rate_group, const std::string& node) { return rate_group.at("nodes").at(node); }

// Lockstep, the paper's chain for 20 s (200 ticks): the guidance of tick 50 carries a NaN. The
// reel controller refuses it, sends tick 49's command again for tick 50 (marked held), says so
// naming the tick and the field, and counts it; every other tick is computed; the run completes.
TEST(NodeContract, BadGuidanceIsHeldNeverCommanded) {
  const fs::path dir = fresh_dir("contract_bad_guidance");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 20.0, "start_s: 1000", "start_s: 10");
  Background launcher(kTecs + " launch " + scenario.string() + " --without crawler --no-record --out " + (dir / "stack").string(),
                      dir / "launch.log");
  ASSERT_TRUE(eventually([&] { return fs::exists(dir / "stack/launch.json"); }, 30.0)) << read_text(dir / "launch.log");
  TestPlanner planner;
  planner.run(
      read_json(dir / "stack/launch.json"), 3, 100'000'000,
      [](core::Guidance& g) {
        if (g.tick == 50) g.reel_feedforward_m_per_s[0] = std::nan("");
        return true;
      },
      60.0);
  ASSERT_TRUE(launcher.wait_for(30.0)) << read_text(dir / "launch.log");
  ASSERT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");

  const std::string log = read_text(dir / "launch.log");
  EXPECT_NE(
      log.find("reel-controller [tick 50, 5.000 s] tick 50: input refused: tick 50: guidance reel_feedforward_m_per_s[0] is not finite"),
      std::string::npos)
      << log;
  const auto rg = read_json(dir / "stack/rate_group.json");
  const auto& controller = node_report(rg, "reel-controller");
  EXPECT_EQ(controller["mode"], "lockstep");
  EXPECT_EQ(controller["cycles"], 200);
  EXPECT_EQ(controller["refused_inputs"], 1);
  EXPECT_EQ(controller["held_commands"], 1);
  EXPECT_EQ(controller["late_inputs"], 0);
  EXPECT_EQ(rg["late_commands"], 0);
  EXPECT_EQ(node_report(rg, "plant")["refused_inputs"], 0);

  ASSERT_EQ(planner.commands.size(), 200u);
  for (const auto& [tick, c] : planner.commands) {
    EXPECT_EQ(c.source, "reel-controller");
    EXPECT_EQ(c.origin, tick == 50 ? tecs_msg_COMMAND_HELD : tecs_msg_COMMAND_COMPUTED) << "tick " << tick;
  }
  EXPECT_EQ(planner.commands.at(50).reel_rate_m_per_s, planner.commands.at(49).reel_rate_m_per_s);
  EXPECT_EQ(planner.commands.at(50).crawler_rate_m_per_s, planner.commands.at(49).crawler_rate_m_per_s);
  for (double r : planner.commands.at(50).reel_rate_m_per_s) EXPECT_TRUE(std::isfinite(r));
}

// Real time at 100 Hz for 1 s: the planner never sends the guidance of tick 30. The reel
// controller's own rate group finds none at its cycle for tick 30 and holds tick 29's command
// there (it has the guidance of every other tick a whole period early, so on an idle machine it
// holds nothing else; a busy one may add late inputs, which are counted, not failed).
TEST(NodeContract, MissingGuidanceInRealTimeIsHeldAtThatTick) {
  const fs::path dir = fresh_dir("contract_missing_guidance");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 1.0, "control_rate_Hz: 10", "control_rate_Hz: 100");
  std::string yaml = read_text(scenario);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"step_s: 0.1", "step_s: 0.01"}, {"output_interval_s: 1 ", "output_interval_s: 0.01 "}, {"start_s: 1000", "start_s: 0.5"}}) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  }
  std::ofstream(scenario) << yaml;
  Background launcher(
      kTecs + " launch " + scenario.string() + " --mode realtime --without crawler --no-record --out " + (dir / "stack").string(),
      dir / "launch.log");
  ASSERT_TRUE(eventually([&] { return fs::exists(dir / "stack/launch.json"); }, 30.0)) << read_text(dir / "launch.log");
  TestPlanner planner;
  planner.run(
      read_json(dir / "stack/launch.json"), 3, 10'000'000, [](core::Guidance& g) { return g.tick != 30; }, 60.0);
  ASSERT_TRUE(launcher.wait_for(30.0)) << read_text(dir / "launch.log");
  ASSERT_EQ(launcher.exit_code(), 0) << read_text(dir / "launch.log");
  const auto rg = read_json(dir / "stack/rate_group.json");
  const auto& controller = node_report(rg, "reel-controller");
  EXPECT_EQ(controller["mode"], "realtime");
  EXPECT_GE(controller["late_inputs"].get<int>(), 1);
  EXPECT_GE(controller["held_commands"].get<int>(), 1);
  ASSERT_TRUE(controller.contains("period_error_ns"));
  ASSERT_TRUE(planner.commands.count(30)) << read_text(dir / "launch.log");
  EXPECT_EQ(planner.commands.at(30).origin, tecs_msg_COMMAND_HELD);
  RecordProperty("late_inputs", std::to_string(controller["late_inputs"].get<int>()));
}

// Every node's rate group reports its own health, gathered by the launcher: in lockstep each
// answering node ran one cycle per tick, and the guidance went from the planner to the reel
// controller with nothing held.
TEST(NodeContract, EveryNodeReportsItsRateGroup) {
  const fs::path dir = fresh_dir("contract_reports");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 30.0, "start_s: 1000", "start_s: 10");
  ASSERT_EQ(run_logged(kTecs + " launch " + scenario.string() + " --no-record --out " + (dir / "stack").string(), dir / "launch.log"), 0)
      << read_text(dir / "launch.log");
  const auto rg = read_json(dir / "stack/rate_group.json");
  for (const char* node : {"plant", "reel-controller", "crawler"}) {
    ASSERT_TRUE(rg["nodes"].contains(node)) << rg.dump(2);
    const auto& n = rg["nodes"][node];
    EXPECT_EQ(n["cycles"], 300) << node;
    EXPECT_EQ(n["held_commands"], 0) << node;
    EXPECT_EQ(n["refused_inputs"], 0) << node;
    EXPECT_EQ(n["late_inputs"], 0) << node;
    EXPECT_GT(n["max_cycle_ns"].get<std::int64_t>(), 0) << node;
  }
}

}  // namespace
}  // namespace tecs::testing
