#pragma once
// A sweep as a Slurm job array: one array task per block of cases, each running
// `tecs sweep SWEEP --out DIR --case-range FIRST:END` on its node's CPUs into the shared sweep
// folder (each case a file of its own, so tasks need no lock), then `tecs sweep collect DIR`
// merges them. A task that dies leaves its unfinished cases missing; submitting the array again
// runs only those.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace tecs::sweep {

struct SlurmJob {
  std::filesystem::path tecs;        //!< the tecs program the tasks run (absolute)
  std::filesystem::path sweep_file;  //!< absolute
  std::filesystem::path dir;         //!< the sweep folder, absolute, on a file system the nodes share
  std::size_t cases = 0;
  std::size_t cases_per_task = 1;
  unsigned cpus_per_task = 1;
  std::optional<std::string> partition;
  std::optional<std::string> time_limit;  //!< sbatch --time, e.g. 00:30:00
  std::string name;                       //!< the job's name
};

//! Number of array tasks: ceil(cases / cases_per_task).
std::size_t array_tasks(const SlurmJob& job);
//! The sbatch script's text.
std::string slurm_script(const SlurmJob& job);

}  // namespace tecs::sweep
