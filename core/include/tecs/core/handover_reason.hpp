#pragma once
// Why the source whose actuator commands the plant applies changed (tecs.idl HandoverReason;
// the reports' `handovers`).

#include <string_view>

namespace tecs::core {

enum class HandoverReason {
  start,      //!< the source applied from tick 0
  requested,  //!< a handover request (tecs swap, tecs run/launch --swap)
  failover,   //!< the active source was lost: a standby took over
  reverted,   //!< a source handed over to did not answer: the one before went on
};

//! "start", "requested", "failover", "reverted" (the reports' words).
constexpr std::string_view to_string(HandoverReason reason) {
  switch (reason) {
    case HandoverReason::start:
      return "start";
    case HandoverReason::requested:
      return "requested";
    case HandoverReason::failover:
      return "failover";
    case HandoverReason::reverted:
      break;
  }
  return "reverted";
}

}  // namespace tecs::core
