#include "tecs/core/run_result.hpp"

namespace tecs::core {

std::string RunResult::text() const {
  switch (outcome) {
    case RunOutcome::completed:
      return "completed";
    case RunOutcome::interrupted:
      return "interrupted at tick " + std::to_string(tick);
    case RunOutcome::failed:
      break;
  }
  return "failed: " + why;
}

ExitStatus exit_status_of(const RunResult& result) {
  switch (result.outcome) {
    case RunOutcome::completed:
      return ExitStatus::success;
    case RunOutcome::interrupted:
      return ExitStatus::stopped;
    case RunOutcome::failed:
      break;
  }
  return ExitStatus::failed;
}

ExitStatus node_exit_status(int code) {
  switch (code) {
    case exit_code(ExitStatus::success):
      return ExitStatus::success;
    case exit_code(ExitStatus::stopped):
      return ExitStatus::stopped;
    case exit_code(ExitStatus::lost_data):
      return ExitStatus::lost_data;
    default:
      return ExitStatus::failed;
  }
}

}  // namespace tecs::core
