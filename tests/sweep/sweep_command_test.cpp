// `tecs sweep` end to end: a local sweep's rows equal single `tecs run`s of its cases; the
// report draws the Pareto front and every axis; a sweep killed mid-way resumes without running
// a finished case again; a bad sweep file is refused before any case runs; a block of cases
// (a cluster task's) and `collect` name what is missing; the Slurm script runs those blocks.
#include <csignal>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sweep_support.hpp"
#include "tecs/analysis/run_data.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/sweep/case_run.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {
namespace {

TEST(TecsSweep, RowsEqualSingleRunsOfTheirCases) {
  const auto dir = fresh_test_dir("sweep_rows_equal_runs");
  const auto file = write_sweep_file(dir, "grid", kAlphaGammaAxes);
  ASSERT_EQ(run_tecs("sweep " + file.string() + " --out " + (dir / "sweep").string() + " --jobs 2", dir / "sweep.log"), 0)
      << read_text(dir / "sweep.log");
  const auto results = nlohmann::json::parse(read_text(dir / "sweep" / "results.json"));
  ASSERT_EQ(results.at("cases").size(), 4u);
  EXPECT_EQ(results.at("completed"), 4);
  const std::vector<std::pair<double, double>> expected = {{1.0e-3, 2}, {1.0e-3, 4}, {1.4e-3, 2}, {1.4e-3, 4}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& row = results.at("cases").at(i);
    const fs::path case_file = dir / "sweep" / "cases" / ("0000" + std::to_string(i) + ".yaml");
    const core::Scenario sc = core::load_scenario(case_file.string());
    EXPECT_EQ(sc.maneuver->alpha_per_s, expected[i].first) << "case " << i;
    EXPECT_EQ(sc.maneuver->gamma, expected[i].second) << "case " << i;

    const fs::path run = dir / ("run" + std::to_string(i));
    ASSERT_EQ(run_tecs("run " + case_file.string() + " --out " + run.string() + " --quiet", dir / "run.log"), 0)
        << read_text(dir / "run.log");
    sweep::CaseResult alone;
    sweep::crawl_figures(analysis::read_run(run), alone);
    for (const char* k :
         {"crawl_start_s", "crawl_end_s", "crawl_time_s", "final_distance_m", "final_distance_error_m", "peak_crawl_speed_m_per_s",
          "station_peak_front_g", "station_peak_side_g", "station_peak_long_g", "station_peak_g"}) {
      EXPECT_EQ(row.at(k).get<double>(), to_json(alone).at(k).get<double>()) << "case " << i << " " << k;
    }
    const auto summary = nlohmann::json::parse(read_text(run / "summary.json"));
    EXPECT_EQ(row.at("sim_time_s").get<double>(), summary.at("sim_time_s").get<double>());
  }
  // results.csv: a header of index, the keys, status and the figures; one row per case.
  const std::string csv = read_text(dir / "sweep" / "results.csv");
  EXPECT_EQ(csv.rfind("index,maneuver.alpha_per_s,maneuver.gamma,simulation.output_interval_s,status,crawl_start_s,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("\n3,1.4e-3,4,10,completed,"), std::string::npos) << csv;
}

bool dominated(const nlohmann::json& p, const nlohmann::json& cases) {
  const double x = p.at("crawl_time_s"), y = p.at("station_peak_g");
  for (const auto& q : cases) {
    const double qx = q.at("crawl_time_s"), qy = q.at("station_peak_g");
    if (qx <= x && qy <= y && (qx < x || qy < y)) return true;
  }
  return false;
}

TEST(TecsSweep, ReportDrawsTheParetoFrontAndEveryAxis) {
  const auto dir = fresh_test_dir("sweep_report");
  const auto file = write_sweep_file(dir, "grid", kAlphaGammaAxes);
  ASSERT_EQ(run_tecs("sweep " + file.string() + " --out " + (dir / "sweep").string(), dir / "sweep.log"), 0)
      << read_text(dir / "sweep.log");
  ASSERT_EQ(run_tecs("sweep report " + (dir / "sweep").string(), dir / "report.log"), 0) << read_text(dir / "report.log");
  const fs::path out = dir / "sweep" / "report";
  for (const char* png : {"pareto.png", "axis_0.png", "axis_1.png", "axis_2.png"}) {
    ASSERT_TRUE(fs::exists(out / png)) << png;
    EXPECT_GT(fs::file_size(out / png), 20000u) << png;  // real curves, not an empty frame (~10 kB)
    EXPECT_NE(read_text(out / "report.md").find("](" + std::string(png) + ")"), std::string::npos) << png;
    EXPECT_NE(read_text(out / "report.html").find("<img src=\"" + std::string(png) + "\""), std::string::npos) << png;
  }
  // The front the report names is the definition's: exactly the undominated cases.
  const auto results = nlohmann::json::parse(read_text(dir / "sweep" / "results.json"));
  const auto report = nlohmann::json::parse(read_text(out / "report.json"));
  std::set<std::size_t> front, expected;
  for (const auto& i : report.at("pareto_front")) front.insert(i.get<std::size_t>());
  for (const auto& c : results.at("cases")) {
    if (!dominated(c, results.at("cases"))) expected.insert(c.at("index").get<std::size_t>());
  }
  EXPECT_EQ(front, expected);
  EXPECT_FALSE(front.empty());
  EXPECT_NE(read_text(out / "report.md").find(std::to_string(front.size()) + " of the 4 completed cases are on the front"),
            std::string::npos);
}

//! Starts `tecs ARGS...` as a child (output to LOG); returns its pid.
pid_t spawn_tecs(const std::vector<std::string>& args, const fs::path& log) {
  const std::string exe = tecs::testing::tecs_exe().string();  // before fork: the child only execs
  std::vector<char*> argv = {const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen(log.c_str(), "a", stdout);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

std::size_t results_in(const fs::path& cases) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(cases)) n += e.path().extension() == ".json";
  return n;
}

TEST(TecsSweep, ResumesAfterAKillWithoutRunningAFinishedCaseAgain) {
  const auto dir = fresh_test_dir("sweep_resume");
  const auto file = write_sweep_file(dir, "six", "  - key: maneuver.gamma\n    values: [2, 3, 4, 5, 6, 7]\n");
  const fs::path out = dir / "sweep";
  const pid_t pid = spawn_tecs({"sweep", file.string(), "--out", out.string(), "--jobs", "1"}, dir / "first.log");
  ASSERT_GT(pid, 0);
  // Killed hard (no chance to tidy) once two cases are written: each takes ~1 s here.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(fs::exists(out / "cases") && results_in(out / "cases") >= 2) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it was killed: " << read_text(dir / "first.log");
  const std::size_t done = results_in(out / "cases");
  ASSERT_GE(done, 2u);
  ASSERT_LT(done, 6u) << "all cases finished before the kill";
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out / "cases")) {
    if (e.path().extension() == ".json") before[e.path().filename()] = read_text(e.path());
  }

  ASSERT_EQ(run_tecs("sweep " + file.string() + " --out " + out.string() + " --jobs 1 --log-level info", dir / "second.log"), 0)
      << read_text(dir / "second.log");
  const std::string log = read_text(dir / "second.log");
  EXPECT_NE(log.find("6 cases in range, " + std::to_string(done) + " already done, " + std::to_string(6 - done) + " run"),
            std::string::npos)
      << log;
  for (const auto& [name, text] : before) EXPECT_EQ(read_text(out / "cases" / name), text) << name << " was run again";
  const auto results = nlohmann::json::parse(read_text(out / "results.json"));
  EXPECT_EQ(results.at("completed"), 6);
  EXPECT_EQ(results.at("missing"), 0);
}

TEST(TecsSweep, ABadSweepFileIsRefusedBeforeAnyCaseRuns) {
  const auto dir = fresh_test_dir("sweep_bad_file");
  const auto file = write_sweep_file(dir, "bad", "  - key: maneuver.alpha_per_s\n    values: [1.0e-3, -1]\n");
  EXPECT_EQ(run_tecs("sweep " + file.string() + " --out " + (dir / "sweep").string(), dir / "sweep.log"), 2);
  const std::string log = read_text(dir / "sweep.log");
  EXPECT_NE(log.find(file.string() + ":5:22: axes[0].values[1]: maneuver.alpha_per_s = -1 on "), std::string::npos) << log;
  EXPECT_NE(log.find("must be > 0"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "sweep")) << "nothing is written for a refused sweep";

  const auto unknown = write_sweep_file(dir, "unknown", "  - key: maneuver.gama\n    values: [2]\n");
  EXPECT_EQ(run_tecs("sweep " + unknown.string() + " --out " + (dir / "sweep").string(), dir / "unknown.log"), 2);
  EXPECT_NE(read_text(dir / "unknown.log").find(unknown.string() + ":4:10: axes[0].key: maneuver.gama = 2 on "), std::string::npos)
      << read_text(dir / "unknown.log");
  EXPECT_NE(read_text(dir / "unknown.log").find("did you mean 'gamma'?"), std::string::npos);
}

TEST(TecsSweep, ABlockOfCasesAndCollectNameWhatIsMissing) {
  const auto dir = fresh_test_dir("sweep_block");
  const auto file = write_sweep_file(dir, "grid", kAlphaGammaAxes);
  const fs::path out = dir / "sweep";
  ASSERT_EQ(run_tecs("sweep " + file.string() + " --out " + out.string() + " --case-range 1:3", dir / "block.log"), 0)
      << read_text(dir / "block.log");
  EXPECT_EQ(results_in(out / "cases"), 2u);
  EXPECT_TRUE(fs::exists(out / "cases" / "00001.json"));
  EXPECT_TRUE(fs::exists(out / "cases" / "00002.json"));
  EXPECT_FALSE(fs::exists(out / "results.csv")) << "a block leaves merging to collect";
  EXPECT_EQ(run_tecs("sweep collect " + out.string(), dir / "collect.log"), 3) << read_text(dir / "collect.log");
  EXPECT_NE(read_text(dir / "collect.log").find("4 cases: 2 completed, 0 failed or refused, 2 missing (cases 0, 3)"), std::string::npos)
      << read_text(dir / "collect.log");
  const std::string csv = read_text(out / "results.csv");
  EXPECT_NE(csv.find("\n0,1.0e-3,2,10,missing,"), std::string::npos) << csv;  // with its inputs, from the sweep file
  EXPECT_NE(csv.find("\n3,1.4e-3,4,10,missing,"), std::string::npos) << csv;
  EXPECT_EQ(run_tecs("sweep " + file.string() + " --out " + out.string() + " --case-range 3:9", dir / "range.log"), 2);
  EXPECT_NE(read_text(dir / "range.log").find("--case-range 3:9: needs FIRST < END <= 4"), std::string::npos)
      << read_text(dir / "range.log");

  // The Slurm script: 4 cases in blocks of 3 are tasks 0-1, each the block of its array index.
  ASSERT_EQ(run_tecs("sweep " + file.string() + " --slurm " + (dir / "slurm").string() + " --cases-per-task 3", dir / "slurm.log"), 0)
      << read_text(dir / "slurm.log");
  const std::string script = read_text(dir / "slurm" / "sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-1\n"), std::string::npos) << script;
  EXPECT_NE(script.find("--case-range \"$first:$end\""), std::string::npos) << script;
  EXPECT_TRUE(fs::is_directory(dir / "slurm" / "slurm")) << "sbatch needs the log folder to exist";
  // Run the script's block arithmetic as Slurm would for task 1: cases 3 to 3.
  ASSERT_EQ(std::system(("cd " + dir.string() + " && SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1 bash " +
                         (dir / "slurm" / "sweep.sbatch").string() + " > task1.log 2>&1")
                            .c_str()),
            0)
      << read_text(dir / "task1.log");
  EXPECT_EQ(results_in(dir / "slurm" / "cases"), 1u);
  EXPECT_TRUE(fs::exists(dir / "slurm" / "cases" / "00003.json"));
}

}  // namespace
}  // namespace tecs::testing
