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

//! A process's exit status: one table for every command and node (README, "Exit status").
//!   0 success: it did what was asked; the check agreed
//!   1 failed: the check did not hold (verify, replay, swap not applied), or the run failed
//!     (a peer lost, a node died)
//!   2 bad input or nothing to work on: an option, a file or a name refused before anything
//!     ran, a wait for peers that timed out, or a stop by a signal before the end (every
//!     file it wrote complete)
//!   3 it ran, but lost data (a recording's samples, a full disk)
enum class ExitStatus : int {
  success = 0,
  failed = 1,
  bad_input = 2,  //!< an option, a file or a name refused; nothing to work on (a wait timed out)
  stopped = 2,    //!< stopped by a signal before the end (its files complete)
  lost_data = 3,
};

//! A run's result as an exit status: completed 0, interrupted 2, failed 1.
ExitStatus exit_status_of(const RunResult& result);

constexpr int exit_code(ExitStatus status) { return static_cast<int>(status); }
//! The status a node's exit code stands for (other codes: failed).
ExitStatus node_exit_status(int code);

}  // namespace tecs::core
