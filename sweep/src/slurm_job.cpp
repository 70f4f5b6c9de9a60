#include "tecs/sweep/slurm_job.hpp"

#include <sstream>

namespace tecs::sweep {

namespace {
//! A word for bash inside single quotes.
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::size_t array_tasks(const SlurmJob& job) { return (job.cases + job.cases_per_task - 1) / job.cases_per_task; }

std::string slurm_script(const SlurmJob& job) {
  const std::filesystem::path logs = job.dir / "slurm";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Made by `tecs sweep " << job.sweep_file.string() << " --slurm " << job.dir.string() << "`:\n"
    << "# " << job.cases << " cases in " << array_tasks(job) << " array tasks of up to " << job.cases_per_task << ".\n"
    << "# Submit:   sbatch " << (job.dir / "sweep.sbatch").string() << "\n"
    << "# Then:     " << job.tecs.string() << " sweep collect " << job.dir.string() << "\n"
    << "#SBATCH --job-name=" << job.name << "\n"
    << "#SBATCH --array=0-" << array_tasks(job) - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.cpus_per_task << "\n"
    << "#SBATCH --output=" << (logs / "task-%A_%a.log").string() << "\n";
  if (job.partition) s << "#SBATCH --partition=" << *job.partition << "\n";
  if (job.time_limit) s << "#SBATCH --time=" << *job.time_limit << "\n";
  s << "set -euo pipefail\n"
    << "per_task=" << job.cases_per_task << "\n"
    << "cases=" << job.cases << "\n"
    << "first=$(( SLURM_ARRAY_TASK_ID * per_task ))\n"
    << "end=$(( first + per_task < cases ? first + per_task : cases ))\n"
    << "exec " << shell_quoted(job.tecs.string()) << " sweep " << shell_quoted(job.sweep_file.string()) << " --out "
    << shell_quoted(job.dir.string()) << " --case-range \"$first:$end\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --quiet\n";
  return s.str();
}

}  // namespace tecs::sweep
