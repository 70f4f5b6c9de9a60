#pragma once
// A change of the source whose actuator commands the plant applies, and why it changed: the
// record of a run's handovers (rate_group.json, summary.json, launch.json: `handovers`) and the
// reason tecs/ControlAuthority carries.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tecs/core/handover_reason.hpp"

namespace tecs::engine {

using core::HandoverReason;
using core::to_string;

struct Handover {
  std::int64_t tick = 0;  //!< the first tick applied from `to`
  std::string from, to;
  HandoverReason reason = HandoverReason::requested;
  std::int64_t request_id = -1;  //!< the request's id (-1: none: the command line, a failover)
};

//! [{tick, from, to, reason, request_id (when there was one)}, ...]
nlohmann::json handovers_json(const std::vector<Handover>& handovers);

}  // namespace tecs::engine
