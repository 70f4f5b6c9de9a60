// Sweeps in process: the rows do not depend on the number of threads; a finished case is not
// run again; a combination the loader refuses and a run that stops are rows with their error,
// and the sweep goes on.
#include <filesystem>

#include <gtest/gtest.h>

#include "tecs/sweep/sweep_runner.hpp"
#include "test_output_dir.hpp"
#include "tree_paths.hpp"

namespace tecs::sweep {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;

const std::string kFolder = tecs::testing::source_dir().string() + "/scenarios/sweeps";

struct Sweep {
  SweepFile file;
  std::vector<SweepCase> cases;
  BaseScenario base;
};

Sweep sweep_of(const std::string& axes) {
  SweepFile f = parse_sweep_file("name: runner_test\nbase: ../crawl_1km_to_5km.yaml\naxes:\n" + axes, "runner_test.yaml", kFolder);
  BaseScenario base(f.base_scenario);
  check_axes(f, base);
  auto cases = expand_cases(f);
  return {std::move(f), std::move(cases), std::move(base)};
}

SweepProgress run(const Sweep& s, const fs::path& dir, unsigned jobs, std::vector<std::size_t>* ran = nullptr) {
  const SweepFolder folder(dir);
  folder.write_description(s.file);
  SweepRunOptions opt;
  opt.jobs = jobs;
  opt.on_case = [&](const SweepProgress&, const CaseResult& r) {
    if (ran) ran->push_back(r.index);
  };
  return run_sweep(s.file, s.cases, s.base, folder, opt);
}

//! A result as JSON without its wall time (the only field that may differ between runs).
nlohmann::json without_wall_time(CaseResult r) {
  r.wall_time_s = 0.0;
  return to_json(r);
}

// The paper's crawl at two rates and two shapes, sampled every 10 s.
const char* kGrid =
    "  - key: maneuver.alpha_per_s\n    values: [1.0e-3, 1.4e-3]\n"
    "  - key: maneuver.gamma\n    values: [2, 4]\n"
    "  - key: simulation.output_interval_s\n    values: [10]\n";

TEST(SweepRunner, RowsDoNotDependOnThreadsAndFinishedCasesAreNotRunAgain) {
  const Sweep s = sweep_of(kGrid);
  const fs::path one = fresh_test_dir("sweep_runner_one"), two = fresh_test_dir("sweep_runner_two");
  const SweepProgress p1 = run(s, one, 1);
  const SweepProgress p2 = run(s, two, 2);
  EXPECT_EQ(p1.total, 4u);
  EXPECT_EQ(p1.ran, 4u);
  EXPECT_EQ(p2.ran, 4u);
  EXPECT_EQ(p1.not_completed, 0u);
  const Collected a = read_results(one), b = read_results(two);
  ASSERT_EQ(a.cases.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(without_wall_time(a.cases[i]), without_wall_time(b.cases[i])) << "case " << i;
    EXPECT_TRUE(a.cases[i].completed()) << a.cases[i].status;
    EXPECT_TRUE(a.cases[i].crawl_ended);
    // The paper's crawl reaches its 5 km within 2 m (docs/results.md), whatever the law's shape.
    EXPECT_LT(std::abs(*a.cases[i].final_distance_error_m), 2.0) << "case " << i;
  }
  // A faster law crawls sooner and pushes the Station harder (Eq. 3: speed ~ alpha).
  EXPECT_LT(*a.cases[2].crawl_time_s, *a.cases[0].crawl_time_s);
  EXPECT_GT(*a.cases[2].station_peak_front_g, *a.cases[0].station_peak_front_g);

  // Again: nothing runs. Then one case's result is of other settings (an edited sweep): that one runs.
  std::vector<std::size_t> ran;
  const SweepProgress again = run(s, one, 2, &ran);
  EXPECT_EQ(again.already_done, 4u);
  EXPECT_EQ(again.ran, 0u);
  CaseResult other = a.cases[1];
  other.settings[1].value = "3";
  SweepFolder(one).write_result(other);
  const SweepProgress after_edit = run(s, one, 2, &ran);
  EXPECT_EQ(after_edit.already_done, 3u);
  EXPECT_EQ(ran, (std::vector<std::size_t>{1}));
  EXPECT_EQ(without_wall_time(read_results(one).cases[1]), without_wall_time(a.cases[1]));
}

TEST(SweepRunner, ARefusedCombinationAndAStoppedRunAreRows) {
  // start_s 4000 with duration 3000 is refused (the crawl must start inside the run), though
  // each value alone is accepted; target 9800 m takes the elevator to the end of the upper
  // tether, and the plant stops the run there.
  const Sweep s = sweep_of(
      "  - key: maneuver.start_s\n    values: [1000, 4000]\n"
      "  - key: simulation.duration_s\n    values: [3000]\n"
      "  - key: maneuver.target_distance_m\n    values: [5000, 9800]\n"
      "  - key: simulation.output_interval_s\n    values: [10]\n");
  const fs::path dir = fresh_test_dir("sweep_runner_failures");
  const SweepProgress p = run(s, dir, 2);
  EXPECT_EQ(p.ran, 4u);
  const Collected c = read_results(dir);
  ASSERT_EQ(c.cases.size(), 4u);
  // Cases 0 and 1 run 2000 s of a crawl that takes ~10^4 s: completed, and said to end mid-crawl.
  for (std::size_t i : {0u, 1u}) {
    EXPECT_TRUE(c.cases[i].completed()) << c.cases[i].status;
    EXPECT_FALSE(c.cases[i].crawl_ended) << "case " << i;
    EXPECT_EQ(c.cases[i].crawl_end_s, 3000.0) << "case " << i;
  }
  EXPECT_EQ(c.cases[2].status.rfind("refused: maneuver.start_s: must be < simulation.duration_s (3000 s)", 0), 0u) << c.cases[2].status;
  EXPECT_EQ(c.cases[3].status.rfind("refused: ", 0), 0u) << c.cases[3].status;
  EXPECT_EQ(c.completed + c.not_completed, 4u);

  // The long crawl to 9800 m over the paper's 15000 s: the plant stops it at the end of travel,
  // naming the tick and the segment; the row keeps what ran.
  const Sweep far = sweep_of(
      "  - key: maneuver.target_distance_m\n    values: [9800]\n"
      "  - key: simulation.output_interval_s\n    values: [10]\n");
  const fs::path far_dir = fresh_test_dir("sweep_runner_end_of_travel");
  run(far, far_dir, 1);
  const CaseResult r = read_results(far_dir).cases.at(0);
  EXPECT_NE(r.status.find("failed: tick "), std::string::npos) << r.status;
  EXPECT_NE(r.status.find("segment 2 would reach a natural length"), std::string::npos) << r.status;
  EXPECT_GT(r.sim_time_s, 1000.0);
  EXPECT_LT(r.sim_time_s, 15000.0);
  ASSERT_TRUE(r.crawl_start_s);
  EXPECT_NEAR(*r.crawl_start_s, 1000.0, 100.0);  // the figures of what ran are kept
}

}  // namespace
}  // namespace tecs::sweep
