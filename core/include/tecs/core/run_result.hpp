#pragma once
// How a run ended, and the exit status a TECS process returns: typed values between the parts
// (the plant's drivers, the nodes, the launcher, the commands), never strings compared as text
// or exit codes tested by number. The text of a result is what summary.json's `status` says.

#include <cstdint>
#include <string>

namespace tecs::core {

enum class RunOutcome { completed, interrupted, failed };

struct RunResult {
  RunOutcome outcome = RunOutcome::completed;
  std::int64_t tick = 0;  //!< interrupted: the tick it stopped at
  std::string why;        //!< failed: what went wrong

  static RunResult completed() { return {}; }
  static RunResult interrupted(std::int64_t tick) { return {RunOutcome::interrupted, tick, {}}; }
  static RunResult failed(std::string why) { return {RunOutcome::failed, 0, std::move(why)}; }

  bool ok() const { return outcome == RunOutcome::completed; }
  //! "completed", "interrupted at tick K" or "failed: WHY".
  std::string text() const;
};

//! A process's exit status (README, "Exit status"). A node stopped by a signal and a command
//! given bad input share 2: the one is never the other's child.
enum class ExitStatus : int {
  success = 0,    //!< the run completed; the check agreed
  failed = 1,     //!< the run failed (a peer lost, a node died), or the check did not hold
  stopped = 2,    //!< a node stopped by a signal (its files complete)
  bad_input = 2,  //!< a command refused its input (a file, an option)
  lost_data = 3,  //!< the run completed but its recording lost samples
};

constexpr int exit_code(ExitStatus status) { return static_cast<int>(status); }
//! The status a node's exit code stands for (other codes: failed).
ExitStatus node_exit_status(int code);

}  // namespace tecs::core
