// The sweep as a Slurm job array on a real, one-node cluster: munged, slurmctld and slurmd
// started on loopback by scripts/slurm_cluster.sh in the test's folder (and stopped, by their
// pids, whatever happens), `tecs sweep --slurm`, sbatch, the tasks run, `tecs sweep collect`:
// the rows equal the local sweep's, case by case.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "sweep_support.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {
namespace {

//! Runs a shell command with the cluster's configuration; returns its exit status, output to LOG.
int run_with_cluster(const fs::path& cluster, const std::string& command, const fs::path& log) {
  const std::string line =
      "SLURM_CONF=" + (cluster / "slurm.conf").string() + " timeout -k 30 120 " + command + " > " + log.string() + " 2>&1";
  return WEXITSTATUS(std::system(line.c_str()));
}

class SlurmCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("slurm_sweep");
    cluster_ = dir_ / "c";
    const std::string start = "bash " + tecs::testing::source_dir().string() + "/scripts/slurm_cluster.sh start " + cluster_.string() +
                              " > " + (dir_ / "cluster.log").string() + " 2>&1";
    ASSERT_EQ(WEXITSTATUS(std::system(start.c_str())), 0) << read_text(dir_ / "cluster.log");
  }
  void TearDown() override {
    const std::string stop = "bash " + tecs::testing::source_dir().string() + "/scripts/slurm_cluster.sh stop " + cluster_.string() +
                             " >> " + (dir_ / "cluster.log").string() + " 2>&1";
    EXPECT_EQ(WEXITSTATUS(std::system(stop.c_str())), 0) << read_text(dir_ / "cluster.log");
  }
  fs::path dir_, cluster_;
};

//! The job id sbatch printed ("Submitted batch job 12").
std::string job_id(const std::string& sbatch_output) {
  const auto at = sbatch_output.rfind(' ');
  return at == std::string::npos ? "" : sbatch_output.substr(at + 1, sbatch_output.find_last_not_of('\n') - at);
}

TEST_F(SlurmCluster, AJobArrayGivesTheLocalSweepsRows) {
  const auto file = write_sweep_file(dir_, "grid", kAlphaGammaAxes);
  const fs::path local = dir_ / "local", shared = dir_ / "shared";
  ASSERT_EQ(run_tecs("sweep " + file.string() + " --out " + local.string() + " --jobs 2", dir_ / "local.log"), 0)
      << read_text(dir_ / "local.log");
  // 4 cases, 2 per task: an array of 2 tasks.
  ASSERT_EQ(run_tecs("sweep " + file.string() + " --slurm " + shared.string() + " --cases-per-task 2", dir_ / "slurm.log"), 0)
      << read_text(dir_ / "slurm.log");
  ASSERT_EQ(run_with_cluster(cluster_, "sbatch " + (shared / "sweep.sbatch").string(), dir_ / "sbatch.log"), 0)
      << read_text(dir_ / "sbatch.log");
  const std::string job = job_id(read_text(dir_ / "sbatch.log"));
  ASSERT_FALSE(job.empty()) << read_text(dir_ / "sbatch.log");
  // Wait until the job's tasks have all left the queue (bounded: 4 cases of ~1 s each).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  bool done = false;
  while (!done && std::chrono::steady_clock::now() < deadline) {
    run_with_cluster(cluster_, "squeue -h -j " + job + " -o %i", dir_ / "squeue.log");
    done = read_text(dir_ / "squeue.log").find(job) == std::string::npos;
    if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  ASSERT_TRUE(done) << "job " << job << " still queued after 240 s: " << read_text(dir_ / "squeue.log");
  // Each task wrote its log where the script says, and ran its own block.
  std::size_t task_logs = 0;
  for (const auto& e : fs::directory_iterator(shared / "slurm")) task_logs += e.path().extension() == ".log";
  EXPECT_EQ(task_logs, 2u);

  ASSERT_EQ(run_tecs("sweep collect " + shared.string(), dir_ / "collect.log"), 0)
      << read_text(dir_ / "collect.log") << read_text(cluster_ / "log" / "slurmctld.log");
  const auto cluster_rows = rows_without_wall_time(shared), local_rows = rows_without_wall_time(local);
  ASSERT_EQ(cluster_rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cluster_rows[i], local_rows[i]) << "case " << i;
    EXPECT_EQ(cluster_rows[i].at("status"), "completed");
  }
  // Slurm's own record: both array tasks ended with exit code 0.
  const std::string record = read_text(cluster_ / "log" / "jobcomp.log");
  std::size_t completed = 0;
  for (auto at = record.find("JobState=COMPLETED"); at != std::string::npos; at = record.find("JobState=COMPLETED", at + 1)) ++completed;
  EXPECT_EQ(completed, 2u) << record;
}

}  // namespace
}  // namespace tecs::testing
