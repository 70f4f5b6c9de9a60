// `tecs sweep`: parametric sweeps of the crawl (tecs::sweep). The cases run in this process on
// worker threads, or as a Slurm job array; `report` draws them, `collect` merges a cluster's.
//
//   tecs sweep SWEEP.yaml --out DIR [--jobs N] [--case-range FIRST:END]
//   tecs sweep SWEEP.yaml --slurm DIR [--cases-per-task K] [--cpus-per-task C]
//   tecs sweep collect DIR
//   tecs sweep report DIR [--out OUT]
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/sweep/case_scenario.hpp"
#include "tecs/sweep/slurm_job.hpp"
#include "tecs/sweep/sweep_file.hpp"
#include "tecs/sweep/sweep_folder.hpp"
#include "tecs/sweep/sweep_report.hpp"
#include "tecs/sweep/sweep_runner.hpp"

namespace tecs::apps {

namespace fs = std::filesystem;

namespace {
struct SweepCliOptions {
  std::string sweep_file;
  std::string out;
  std::string slurm;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::string case_range;  // FIRST:END
  bool quiet = false;
  std::size_t cases_per_task = 0;  // 0: about 100 tasks at most
  unsigned cpus_per_task = 1;
  std::string partition, time_limit;
  std::string collect_dir;
  std::string report_dir, report_out, gnuplot = "gnuplot";
};

//! FIRST:END (END one past the last) within [0, cases].
std::pair<std::size_t, std::size_t> parse_case_range(const std::string& text, std::size_t cases) {
  const auto colon = text.find(':');
  std::size_t first = 0, end = 0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    first = std::stoul(text.substr(0, colon));
    end = std::stoul(text.substr(colon + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--case-range " + text + ": expected FIRST:END, e.g. 0:10 (cases 0 to 9)");
  }
  if (first >= end || end > cases) {
    throw std::invalid_argument("--case-range " + text + ": needs FIRST < END <= " + std::to_string(cases) + " (the sweep's cases)");
  }
  return {first, end};
}

//! "1 h 02 min", "4 min 05 s", "12 s".
std::string duration_text(double s) {
  char b[48];
  const long long t = std::llround(s);
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%lld h %02lld min", t / 3600, t / 60 % 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%lld min %02lld s", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%lld s", t);
  return b;
}

//! The one-line progress of a sweep on a terminal: cases done, failed, rate and time left.
class SweepProgressLine {
 public:
  explicit SweepProgressLine(bool enabled) : enabled_(enabled) {}
  void update(const sweep::SweepProgress& p) {
    if (!enabled_) return;
    const std::size_t left = p.total - p.already_done - p.ran;
    const double per_case_s = p.ran ? p.wall_s / static_cast<double>(p.ran) : 0.0;
    std::fprintf(stderr, "\r  cases %zu / %zu (%zu failed)   %.1f cases/min   %s left   ", p.already_done + p.ran, p.total, p.not_completed,
                 p.wall_s > 0.0 ? 60.0 * static_cast<double>(p.ran) / p.wall_s : 0.0,
                 duration_text(per_case_s * static_cast<double>(left)).c_str());
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
};

struct SweepPlan {
  sweep::SweepFile file;
  std::vector<sweep::SweepCase> cases;
  std::unique_ptr<sweep::BaseScenario> base;
};

//! Reads the sweep file and its base, makes the cases and tries every value: all before a case runs.
SweepPlan plan_sweep(const std::string& path) {
  SweepPlan plan;
  plan.file = sweep::load_sweep_file(path);
  plan.base = std::make_unique<sweep::BaseScenario>(plan.file.base_scenario);
  sweep::check_axes(plan.file, *plan.base);
  plan.cases = sweep::expand_cases(plan.file);
  return plan;
}

// The indices of the cases with `status`, as ranges: "3-5, 9".
std::string cases_with(const sweep::Collected& c, const std::string& status) {
  std::string out;
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    if (c.cases[i].status != status) continue;
    std::size_t last = i;
    while (last + 1 < c.cases.size() && c.cases[last + 1].status == status) ++last;
    out += (out.empty() ? "" : ", ") + std::to_string(c.cases[i].index) + (last > i ? "-" + std::to_string(c.cases[last].index) : "");
    i = last;
  }
  return out;
}

int collect(const fs::path& dir, const std::vector<sweep::SweepCase>* plan) {
  const sweep::Collected c = sweep::read_results(dir, plan);
  sweep::write_results(dir, c);
  const std::string what = std::to_string(c.cases.size()) + " cases: " + std::to_string(c.completed) + " completed, " +
                           std::to_string(c.not_completed) + " failed or refused, " + std::to_string(c.missing) + " missing" +
                           (c.missing ? " (cases " + cases_with(c, "missing") + ")" : "") + "; wrote " + (dir / "results.csv").string() +
                           ", " + (dir / "results.json").string();
  if (c.missing) {
    exec::say("tecs sweep: {} (run the sweep again, or resubmit the job array, to run the missing ones)", what);
    return core::exit_code(core::ExitStatus::lost_data);
  }
  exec::say("tecs sweep: {}", what);
  return core::exit_code(core::ExitStatus::success);
}

int run_local(const SweepCliOptions& o, const SweepPlan& plan) {
  const sweep::SweepFolder folder(o.out);
  folder.write_description(plan.file);
  sweep::SweepRunOptions run;
  run.jobs = std::max(1u, o.jobs);
  if (!o.case_range.empty()) std::tie(run.first, run.end) = parse_case_range(o.case_range, plan.cases.size());
  const exec::StopOnSignal stop_on_signal;
  run.stop_requested = [] { return exec::stop_requested(); };
  SweepProgressLine line(!o.quiet && isatty(STDERR_FILENO));
  run.on_case = [&](const sweep::SweepProgress& p, const sweep::CaseResult& r) {
    if (!r.completed()) exec::log::warn("tecs sweep: case {}: {}", r.index, r.status);
    line.update(p);
  };
  const sweep::SweepProgress p = sweep::run_sweep(plan.file, plan.cases, *plan.base, folder, run);
  line.finish();
  exec::say("tecs sweep: {}: {} cases in range, {} already done, {} run ({} failed or refused) in {:.1f} s on {} threads{}", plan.file.name,
            p.total, p.already_done, p.ran, p.not_completed, p.wall_s, run.jobs,
            exec::stop_requested() ? "; interrupted: the same command resumes" : "");
  const int stopped = core::exit_code(core::ExitStatus::stopped);
  if (!o.case_range.empty()) return exec::stop_requested() ? stopped : 0;  // a cluster task: `collect` merges
  const int status = collect(o.out, &plan.cases);
  return exec::stop_requested() ? stopped : status;
}

int write_slurm(const SweepCliOptions& o, const SweepPlan& plan) {
  const sweep::SweepFolder folder(o.slurm);
  folder.write_description(plan.file);
  sweep::SlurmJob job;
  job.tecs = fs::canonical("/proc/self/exe");
  job.sweep_file = fs::absolute(plan.file.path).lexically_normal();
  job.dir = fs::absolute(o.slurm).lexically_normal();
  job.cases = plan.cases.size();
  job.cases_per_task = o.cases_per_task ? o.cases_per_task : std::max<std::size_t>(1, (job.cases + 99) / 100);
  job.cpus_per_task = std::max(1u, o.cpus_per_task);
  if (!o.partition.empty()) job.partition = o.partition;
  if (!o.time_limit.empty()) job.time_limit = o.time_limit;
  job.name = "tecs-sweep-" + plan.file.name;
  fs::create_directories(job.dir / "slurm");
  sweep::write_file_atomically(job.dir / "sweep.sbatch", sweep::slurm_script(job));
  fs::permissions(job.dir / "sweep.sbatch", fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  exec::say("tecs sweep: {} cases in {} array tasks: wrote {}; sbatch it, then tecs sweep collect {}", job.cases, sweep::array_tasks(job),
            (job.dir / "sweep.sbatch").string(), job.dir.string());
  return 0;
}

int run_sweep_command(const SweepCliOptions& o) {
  if (o.sweep_file.empty()) throw std::invalid_argument("a sweep file is needed: tecs sweep SWEEP.yaml --out DIR (tecs sweep --help)");
  if (o.out.empty() == o.slurm.empty())
    throw std::invalid_argument("give exactly one of --out DIR (run here) and --slurm DIR (a job array)");
  const SweepPlan plan = plan_sweep(o.sweep_file);
  return o.slurm.empty() ? run_local(o, plan) : write_slurm(o, plan);
}

int run_collect(const SweepCliOptions& o) {
  const sweep::SweepFolder folder(o.collect_dir);
  const nlohmann::json d = folder.read_description();
  std::optional<SweepPlan> plan;
  try {
    plan = plan_sweep(d.at("sweep_file").get<std::string>());  // for the inputs of missing cases
  } catch (const std::exception& e) {
    exec::log::warn("tecs sweep collect: the sweep file is not readable ({}): missing cases are listed without their inputs", e.what());
  }
  return collect(o.collect_dir, plan && plan->cases.size() == d.at("cases").get<std::size_t>() ? &plan->cases : nullptr);
}

int run_report(const SweepCliOptions& o) {
  collect(o.report_dir, nullptr);
  sweep::SweepReportOptions opt;
  opt.sweep_dir = o.report_dir;
  if (!o.report_out.empty()) opt.out_dir = o.report_out;
  opt.gnuplot = o.gnuplot;
  const sweep::SweepReport r = sweep::write_sweep_report(opt);
  std::string front;
  for (std::size_t i : r.pareto_cases) front += (front.empty() ? "" : ", ") + std::to_string(i);
  exec::say("tecs sweep report: Pareto front (crawl time against the Station's peak acceleration): cases {}; wrote {}, {}",
            front.empty() ? "none" : front, r.report_md.string(), r.report_html.string());
  return 0;
}
}  // namespace

CommandRunner add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCliOptions>();
  auto* cmd =
      app.add_subcommand("sweep",
                         "Parametric sweep of a scenario (docs/sweeps.md): every case in this process on --jobs threads,\n"
                         "resumable, one row per case in DIR/results.csv and .json; or a Slurm job array (--slurm).\n"
                         "Examples:\n  tecs sweep scenarios/sweeps/mht_alpha_gamma.yaml --out out/sweep\n"
                         "  tecs sweep report out/sweep\n"
                         "  tecs sweep scenarios/sweeps/mht_alpha_gamma.yaml --slurm /shared/sweep && sbatch /shared/sweep/sweep.sbatch\n"
                         "  tecs sweep collect /shared/sweep");
  cmd->add_option("sweep_file", o->sweep_file, "Sweep YAML file")->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Sweep folder: run the cases here (created; a case already there is not run again)");
  cmd->add_option("--jobs,-j", o->jobs, "Worker threads (default: every core, " + std::to_string(o->jobs) + ")")
      ->check(nodes::positive_number());
  cmd->add_option("--case-range", o->case_range, "FIRST:END: only cases FIRST to END-1 (a cluster task's block); no results.csv");
  cmd->add_flag("--quiet", o->quiet, "No progress line");
  cmd->add_option("--slurm", o->slurm, "Sweep folder on a shared file system: write DIR/sweep.sbatch, a Slurm job array of the cases");
  cmd->add_option("--cases-per-task", o->cases_per_task, "With --slurm: cases per array task (default: at most 100 tasks)")
      ->check(nodes::positive_number());
  cmd->add_option("--cpus-per-task", o->cpus_per_task, "With --slurm: CPUs of each task, its worker threads (default 1)")
      ->check(nodes::positive_number());
  cmd->add_option("--partition", o->partition, "With --slurm: the partition");
  cmd->add_option("--time", o->time_limit, "With --slurm: each task's time limit, e.g. 00:30:00");
  auto* collect_cmd =
      cmd->add_subcommand("collect", "Merge a sweep folder's case files into DIR/results.csv and .json (after a job array)");
  collect_cmd->add_option("dir", o->collect_dir, "Sweep folder")->required()->check(CLI::ExistingDirectory);
  auto* report_cmd = cmd->add_subcommand("report", "Figures of each output against each swept key, and the Pareto front, in DIR/report");
  report_cmd->add_option("dir", o->report_dir, "Sweep folder")->required()->check(CLI::ExistingDirectory);
  report_cmd->add_option("--out", o->report_out, "Report folder (default DIR/report)");
  report_cmd->add_option("--gnuplot", o->gnuplot, "gnuplot program");
  return [o, collect_cmd, report_cmd] {
    if (collect_cmd->parsed()) return run_collect(*o);
    if (report_cmd->parsed()) return run_report(*o);
    return run_sweep_command(*o);
  };
}

}  // namespace tecs::apps
