// Recording at 1 kHz (label `long`, not in the default run; ~20 s wall on the build machine):
// the paper's crawl at control_rate_Hz 1000 and step_s 0.001 for 60 s of sim time, lockstep,
// every topic recorded: 60001 ticks of every telemetry instance and 60000 commands, none lost,
// and verify agrees bit for bit. The speeds are recorded as test properties, not judged.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../dds/process_helpers.hpp"

namespace tecs::testing {
namespace {

TEST(RecordingRate, AThousandHertzStackIsRecordedWithNoLoss) {
  const fs::path dir = fresh_dir("recording_1khz");
  fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 60.0, "control_rate_Hz: 10", "control_rate_Hz: 1000");
  std::string yaml = read_text(scenario);
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"step_s: 0.1", "step_s: 0.001"}, {"start_s: 1000", "start_s: 10"}}) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  }
  std::ofstream(scenario) << yaml;
  const std::string tecs = (bin_dir() / "tecs").string();
  ASSERT_EQ(
      run_logged(tecs + " launch " + scenario.string() + " --record-instances --out " + (dir / "stack").string(), dir / "launch.log", 180),
      0)
      << read_text(dir / "launch.log");
  const auto stats = nlohmann::json::parse(read_text(dir / "stack/recording.json"));
  EXPECT_EQ(stats["lost"], 0);
  // Frames of ticks 0 .. 59999 and the final state's (tick 60000); commands and guidance 60000.
  EXPECT_EQ(stats["topics"]["tecs/SensorFrame"]["messages"], 60001);
  EXPECT_EQ(stats["topics"]["tecs/SegmentTelemetry"]["messages"], 3 * 60001);
  EXPECT_EQ(stats["topics"]["tecs/AccelSample"]["messages"], 4 * 60001);
  EXPECT_EQ(stats["topics"]["tecs/NavSample"]["messages"], 4 * 60001);
  EXPECT_EQ(stats["topics"]["tecs/ActuatorCommand"]["messages"], 60000);
  EXPECT_EQ(stats["topics"]["tecs/Guidance"]["messages"], 60000);
  const auto rg = nlohmann::json::parse(read_text(dir / "stack/rate_group.json"));
  RecordProperty("ticks_per_wall_second", std::to_string(rg["ticks_per_wall_second"].get<double>()));
  RecordProperty("messages_recorded", std::to_string(stats["messages"].get<std::uint64_t>()));
  RecordProperty("file_bytes", std::to_string(stats["file_bytes"].get<std::uint64_t>()));
  EXPECT_EQ(run_logged(tecs + " verify " + (dir / "stack/recording.mcap").string() + " --controller paper", dir / "verify.log", 60), 0)
      << read_text(dir / "verify.log");
}

}  // namespace
}  // namespace tecs::testing
