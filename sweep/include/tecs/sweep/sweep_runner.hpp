#pragma once
// Runs a sweep's cases on worker threads, each case in process (case_run.hpp), into its
// folder (sweep_folder.hpp): a case already there with the same settings is not run again.
// Cases share nothing (each has its own plant and controllers), so a case's result does not
// depend on the number of threads or on the order the cases run in.

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "tecs/sweep/case_scenario.hpp"
#include "tecs/sweep/sweep_file.hpp"
#include "tecs/sweep/sweep_folder.hpp"

namespace tecs::sweep {

struct SweepProgress {
  std::size_t total = 0;          //!< cases in the range
  std::size_t already_done = 0;   //!< found finished at the start
  std::size_t ran = 0;            //!< run by this call so far
  std::size_t not_completed = 0;  //!< of those, failed or refused
  double wall_s = 0.0;            //!< since the call started
};

struct SweepRunOptions {
  unsigned jobs = 1;                                          //!< worker threads, >= 1
  std::size_t first = 0;                                      //!< first case index
  std::size_t end = std::numeric_limits<std::size_t>::max();  //!< one past the last (clipped to the cases)
  //! Called (from a worker, one at a time) after each case.
  std::function<void(const SweepProgress&, const CaseResult&)> on_case;
  //! Polled before each case: true stops taking new ones (the running ones finish).
  std::function<bool()> stop_requested;
};

//! Runs cases [first, end) not already finished. Returns the final progress.
SweepProgress run_sweep(const SweepFile& sweep, const std::vector<SweepCase>& cases, const BaseScenario& base, const SweepFolder& folder,
                        const SweepRunOptions& options);

//! The header comment of a case's scenario file: which sweep and case, and its settings.
std::string case_header(const SweepFile& sweep, const SweepCase& c);

}  // namespace tecs::sweep
