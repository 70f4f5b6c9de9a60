// The output folder of a standalone run, and `tecs sim` end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tecs/core/orbit_geometry.hpp"
#include "tecs/plant/run_output.hpp"
#include "test_systems.hpp"
#include "tree_paths.hpp"

namespace tecs::plant {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = tecs::testing::binary_dir() / "test_output" / name;
  fs::remove_all(d);
  return d;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RunOutput, HeaderNamesEveryColumnWithItsUnit) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const auto columns = timeseries_columns(sc);
  Plant p(sc);
  EXPECT_EQ(columns.size(), timeseries_row(p.measure()).size());
  for (const auto& c : columns) {
    if (c == "tick") continue;
    EXPECT_NE(c.find('['), std::string::npos) << c << " has no unit";
  }
  EXPECT_EQ(columns.front(), "time[s]");
}

TEST(RunOutput, WritesRowsAndSummary) {
  const core::Scenario sc = testing::paper_chain(2.0, 10.0, 0.1);
  Plant p(sc);
  const fs::path dir = fresh_dir("writes_rows");
  {
    RunOutput out(dir, sc);
    out.write(p.measure());
    testing::run_plant(p, [&](const Plant& pl) { out.write(pl.measure()); });
    out.finish(p.measure(), p.integrator().stats(), p.initial_equilibrium(), 0.01, "completed");
    EXPECT_EQ(out.rows(), 21);
  }
  const std::string csv = read_file(dir / "timeseries.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 22);
  const std::string summary = read_file(dir / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos);
  EXPECT_NE(summary.find("initial_equilibrium"), std::string::npos);
}

// The illumination of the CM is a column, and summary.json lists the terminator crossings:
// an equatorial orbit with the Sun in its plane, started 30 s before the conical penumbra at
// 450 km (which the CM enters at phi = b + a from the anti-sun point), run for 60 s.
TEST(RunOutput, IlluminationColumnAndTerminatorEventsInTheSummary) {
  core::Scenario sc = testing::paper_chain(60.0, 10.0, 0.1);
  sc.orbit.inclination_rad = 0.0;
  sc.orbit.sun_ecliptic_longitude_rad = 0.0;
  sc.environment.shadow_model = core::Environment::ShadowModel::conical;
  const double r = core::kEarthEquatorialRadius_m + 450e3;
  const double entry_from_sun = core::kPi - std::asin(core::kEarthEquatorialRadius_m / r) - 0.00465;
  sc.orbit.argument_of_latitude_rad = entry_from_sun - 30.0 * core::kepler_mean_motion(r);
  Plant p(sc);
  const fs::path dir = fresh_dir("terminator_events");
  const auto columns = timeseries_columns(sc);
  const auto column = std::find(columns.begin(), columns.end(), "cm.illumination[-]");
  ASSERT_NE(column, columns.end());
  {
    RunOutput out(dir, sc);
    out.write(p.measure());
    EXPECT_EQ(timeseries_row(p.measure())[static_cast<std::size_t>(column - columns.begin())], 1.0);
    testing::run_plant(p, [&](const Plant& pl) { out.write(pl.measure()); });
    out.finish(p.measure(), p.integrator().stats(), p.initial_equilibrium(), 0.01, "completed");
  }
  ASSERT_GE(p.terminator_events().size(), 2u);  // penumbra (~8 s), then umbra
  EXPECT_LT(p.measure().illumination_fraction, 1e-12);
  const std::string summary = read_file(dir / "summary.json");
  EXPECT_NE(summary.find("\"terminator_events\""), std::string::npos);
  EXPECT_NE(summary.find("\"enter_penumbra\""), std::string::npos);
  EXPECT_NE(summary.find("\"enter_umbra\""), std::string::npos);
}

TEST(RunOutput, UnwritableFolderIsNamed) {
  const core::Scenario sc = testing::paper_chain(2.0, 10.0, 0.1);
  try {
    RunOutput out("/proc/definitely/not/here", sc);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/definitely/not/here"), std::string::npos);
  }
}

int run(const std::string& command) { return WEXITSTATUS(std::system(command.c_str())); }

// `tecs sim` on a short version of the shipped station keeping writes both files and exits 0;
// a bad scenario exits 1 naming file, line and key.
TEST(TecsSim, RunsAShortScenarioAndRefusesABadOne) {
  const fs::path dir = fresh_dir("tecs_sim");
  fs::create_directories(dir);
  std::string yaml = read_file(tecs::testing::source_dir() / "scenarios/station_keeping.yaml");
  const auto at = yaml.find("duration_s:");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, yaml.find('\n', at) - at, "duration_s: 60");
  std::ofstream(dir / "short.yaml") << yaml;
  const std::string tecs = tecs::testing::tecs_exe().string();
  EXPECT_EQ(run(tecs + " sim " + (dir / "short.yaml").string() + " --out " + (dir / "out").string() + " > " + (dir / "log.txt").string() +
                " 2>&1"),
            0)
      << read_file(dir / "log.txt");
  EXPECT_TRUE(fs::exists(dir / "out/timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/summary.json"));

  std::string bad = yaml;
  const auto mass_at = bad.find("mass_kg: 306000");
  ASSERT_NE(mass_at, std::string::npos);
  bad.replace(mass_at, std::string("mass_kg: 306000").size(), "mass_kg: -5");
  const auto line = 1 + std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(mass_at), '\n');
  std::ofstream(dir / "bad.yaml") << bad;
  EXPECT_EQ(run(tecs + " sim " + (dir / "bad.yaml").string() + " --out " + (dir / "bad_out").string() + " > " +
                (dir / "bad_log.txt").string() + " 2>&1"),
            2);
  const std::string log = read_file(dir / "bad_log.txt");
  EXPECT_NE(log.find("bad.yaml:" + std::to_string(line) + ":"), std::string::npos) << log;
  EXPECT_NE(log.find("bodies[1].mass_kg"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "bad_out")) << "nothing may run on a refused scenario";
}

//! One column of a timeseries.csv, by its header name.
std::vector<double> csv_column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto at = std::find(header.begin(), header.end(), name);
  if (at == header.end()) throw std::runtime_error(csv.string() + " has no column " + name);
  const auto index = static_cast<std::size_t>(at - header.begin());
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t i = 0; i <= index; ++i) std::getline(ls, cell, ',');
    values.push_back(std::stod(cell));
  }
  return values;
}

// `tecs sim` with dopri45 steps across the ticks (says so) and writes the rows `--every-tick`
// writes, the elevator's longitudinal reading the same to 1e-8 m/s^2 (~1e-9 g; the plant's
// own test, free_stepping_test, measures 2e-10 g over an orbit).
TEST(TecsSim, Dopri45StepsAcrossTicks) {
  const fs::path dir = fresh_dir("tecs_sim_free");
  fs::create_directories(dir);
  std::string yaml = read_file(tecs::testing::source_dir() / "scenarios/station_keeping.yaml");
  auto set = [&](const std::string& key, const std::string& value) {
    const auto at = yaml.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    yaml.replace(at, yaml.find('\n', at) - at, key + " " + value);
  };
  set("duration_s:", "600");
  set("method:", "dopri45\n    relative_tolerance: 1e-14\n    absolute_tolerance_m: 1e-9");
  std::ofstream(dir / "dopri45.yaml") << yaml;
  const std::string tecs = tecs::testing::binary_dir().string() + "/bin/tecs sim " + (dir / "dopri45.yaml").string();
  ASSERT_EQ(run(tecs + " --out " + (dir / "free").string() + " > " + (dir / "free.txt").string() + " 2>&1"), 0)
      << read_file(dir / "free.txt");
  ASSERT_EQ(run(tecs + " --every-tick --out " + (dir / "tick").string() + " > " + (dir / "tick.txt").string() + " 2>&1"), 0)
      << read_file(dir / "tick.txt");
  EXPECT_NE(read_file(dir / "free.txt").find("steps across the control ticks"), std::string::npos);
  EXPECT_EQ(read_file(dir / "tick.txt").find("steps across the control ticks"), std::string::npos);
  const auto free = csv_column(dir / "free/timeseries.csv", "elevator.sf_long[m/s^2]");
  const auto tick = csv_column(dir / "tick/timeseries.csv", "elevator.sf_long[m/s^2]");
  ASSERT_EQ(free.size(), tick.size());
  ASSERT_EQ(free.size(), 61u);
  for (std::size_t i = 0; i < free.size(); ++i) EXPECT_NEAR(free[i], tick[i], 1e-8) << "row " << i;
}

}  // namespace
}  // namespace tecs::plant
