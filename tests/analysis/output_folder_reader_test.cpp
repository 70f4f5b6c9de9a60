// Reading a run's output folder (analysis/src/output_folder_reader.cpp, run_data.cpp) and
// deciding its kind (run_kind.cpp): what it reads, and that every refusal names the file, the
// line and the column.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "tecs/analysis/output_folder_reader.hpp"
#include "tecs/analysis/run_kind.hpp"
#include "tree_paths.hpp"

namespace tecs::analysis {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = tecs::testing::binary_dir() / "test_output" / "analysis_reader" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RunDataError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kHeader = "time[s],station.sf_front[m/s^2],crawler.travel[m]\n";

TEST(OutputFolderReader, ReadsColumnsByNameAndUnit) {
  RunData run;
  parse_timeseries_csv(kHeader + "0,1e-7,0\n10,2e-7,0.5\n20,-3e-7,1\n", "t.csv", run);
  ASSERT_EQ(run.rows(), 3u);
  EXPECT_TRUE(run.has("station.sf_front"));
  EXPECT_FALSE(run.has("station.sf_side"));
  EXPECT_DOUBLE_EQ(run.column("station.sf_front", "m/s^2")[2], -3e-7);
  EXPECT_DOUBLE_EQ(run.sample_interval_s(), 10.0);
  EXPECT_TRUE(run.notes.empty());
}

TEST(OutputFolderReader, MissingOrMisunitedColumnsAreNamed) {
  RunData run;
  run.source = "out/x/timeseries.csv";
  parse_timeseries_csv(kHeader + "0,1,0\n1,2,0\n", run.source, run);
  const std::string missing = error_of([&] { run.column("station.sf_long", "m/s^2"); });
  EXPECT_NE(missing.find("out/x/timeseries.csv"), std::string::npos) << missing;
  EXPECT_NE(missing.find("station.sf_long[m/s^2]"), std::string::npos) << missing;
  EXPECT_NE(missing.find("station.sf_front[m/s^2]"), std::string::npos) << "lists what the body has: " << missing;
  const std::string unit = error_of([&] { run.column("crawler.travel", "km"); });
  EXPECT_NE(unit.find("crawler.travel[m]"), std::string::npos) << unit;
  EXPECT_NE(unit.find("[km]"), std::string::npos) << unit;
}

TEST(OutputFolderReader, MalformedLinesNameFileLineAndColumn) {
  RunData a;
  EXPECT_NE(error_of([&] {
              parse_timeseries_csv(kHeader + "0,1,0\n1,x,0\n", "t.csv", a);
            }).find("t.csv:3: column 2 (station.sf_front[m/s^2]): \"x\" is not a number"),
            std::string::npos);
  RunData b;
  EXPECT_NE(error_of([&] { parse_timeseries_csv(kHeader + "0,1\n", "t.csv", b); }).find("t.csv:2: 2 values, the header has 3"),
            std::string::npos);
  RunData c;
  EXPECT_NE(error_of([&] { parse_timeseries_csv(kHeader + "0,nan,0\n", "t.csv", c); }).find("t.csv:2: column 2"), std::string::npos);
  RunData d;
  EXPECT_NE(error_of([&] { parse_timeseries_csv("time[s],a,a\n0,1,2\n", "t.csv", d); }).find("\"a\" appears twice"), std::string::npos);
}

// A run stopped while writing leaves a last line without its newline: it is dropped, with a note.
TEST(OutputFolderReader, AnUnfinishedLastLineIsDroppedWithANote) {
  RunData run;
  parse_timeseries_csv(kHeader + "0,1,0\n10,2,0\n20,3", "t.csv", run);
  EXPECT_EQ(run.rows(), 2u);
  ASSERT_EQ(run.notes.size(), 1u);
  EXPECT_NE(run.notes[0].find("line 4"), std::string::npos) << run.notes[0];
}

TEST(OutputFolderReader, NonUniformSamplingIsNamed) {
  RunData run;
  run.source = "t.csv";
  parse_timeseries_csv(kHeader + "0,1,0\n10,2,0\n25,3,0\n30,3,0\n", "t.csv", run);
  const std::string e = error_of([&] { run.sample_interval_s(); });
  EXPECT_NE(e.find("data row 3"), std::string::npos) << e;
  EXPECT_NE(e.find("uniformly sampled"), std::string::npos) << e;
}

// A folder without a summary or a findable scenario is still read, with notes saying what is missing.
TEST(OutputFolderReader, ReadsAFolderAndNotesWhatIsMissing) {
  const fs::path dir = fresh_dir("no_summary");
  std::ofstream(dir / "timeseries.csv") << kHeader << "0,1,0\n10,2,0\n";
  const RunData run = read_run(dir);
  EXPECT_EQ(run.rows(), 2u);
  EXPECT_EQ(run.source, (dir / "timeseries.csv").string());
  EXPECT_FALSE(run.scenario.has_value());
  ASSERT_FALSE(run.notes.empty());
  EXPECT_NE(run.notes[0].find("summary.json"), std::string::npos);

  std::ofstream(dir / "summary.json") << R"({"scenario": {"name": "x", "file": "no/such/scenario.yaml"},
                                            "status": "completed", "initial_equilibrium": {"rate_rad_per_s": 0.00112}})";
  const RunData with_summary = read_run(dir);
  EXPECT_EQ(with_summary.scenario_name, "x");
  EXPECT_DOUBLE_EQ(with_summary.orbital_rate_rad_per_s.value_or(0.0), 0.00112);
  ASSERT_FALSE(with_summary.notes.empty());
  EXPECT_NE(with_summary.notes[0].find("no/such/scenario.yaml"), std::string::npos) << with_summary.notes[0];

  std::ofstream(dir / "summary.json") << "{ not json";
  EXPECT_NE(error_of([&] { read_run(dir); }).find("summary.json: not valid JSON"), std::string::npos);
}

// The scenario named in summary.json is found relative to a folder above the run folder.
TEST(OutputFolderReader, FindsTheScenarioFromAFolderAbove) {
  const fs::path top = fresh_dir("tree");
  fs::create_directories(top / "scenarios");
  fs::create_directories(top / "out/run");
  fs::copy_file(tecs::testing::source_dir() / "scenarios/station_keeping.yaml", top / "scenarios/sk.yaml");
  std::ofstream(top / "out/run/timeseries.csv") << kHeader << "0,1,0\n10,2,0\n";
  std::ofstream(top / "out/run/summary.json") << R"({"scenario": {"name": "station_keeping", "file": "scenarios/sk.yaml"}})";
  const RunData run = read_run(top / "out/run");
  ASSERT_TRUE(run.scenario.has_value());
  EXPECT_EQ(run.scenario->bodies.size(), 4u);
  EXPECT_EQ(*run.scenario_file, (fs::absolute(top) / "scenarios/sk.yaml").string());
}

TEST(ReadRun, RefusesWhatNoReaderTakes) {
  const fs::path dir = fresh_dir("refused");
  std::ofstream(dir / "run.mcap") << "not yet";
  const std::string e = error_of([&] { read_run(dir / "run.mcap"); });
  EXPECT_NE(e.find("run.mcap"), std::string::npos) << e;
  EXPECT_NE(e.find("not a run this reader can read"), std::string::npos) << e;
  EXPECT_NE(e.find("output folder"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { read_run(dir / "absent"); }).find("no such file or folder"), std::string::npos);
}

// The kind of run: the crawler's travel range against 10 m.
TEST(RunKind, DecidedByTheCrawlersTravel) {
  RunData still, moving;
  parse_timeseries_csv(kHeader + "0,1,0\n10,2,0.17\n20,2,-0.05\n", "a.csv", still);
  parse_timeseries_csv(kHeader + "0,1,0\n10,2,400\n20,2,3963\n", "b.csv", moving);
  const auto a = classify_run(still, "station", "elevator");
  EXPECT_EQ(a.kind, RunKind::station_keeping);
  EXPECT_NEAR(a.travel_range_m, 0.22, 1e-12);
  const auto b = classify_run(moving, "station", "elevator");
  EXPECT_EQ(b.kind, RunKind::maneuver);
  EXPECT_NE(b.reason.find("Figs. 6-7"), std::string::npos);
}

}  // namespace
}  // namespace tecs::analysis
