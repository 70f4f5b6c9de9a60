#pragma once
// A node's rate-group report at the end of its run (--health-report FILE, JSON): what its rate
// group counted (exec/rate_group.hpp), its period errors where it had deadlines, and its
// scheduling. `tecs launch` gathers every node's into the run's rate_group.json (`nodes`).

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "tecs/dds/codec.hpp"
#include "tecs/exec/period_error_histogram.hpp"
#include "tecs/exec/rate_group.hpp"

namespace tecs::nodes {

//! period_errors: null when the group had no deadlines.
nlohmann::json health_json(const std::string& node, dds::TimeMode mode, std::int64_t period_ns, const exec::RateGroupHealth& health,
                           const exec::PeriodErrorHistogram* period_errors);
//! Writes it whole or not at all (nothing when path is empty); false, logged naming the path,
//! when it cannot (a full disk): the node then ends with the lost-data status.
bool write_health_report(const std::string& path, const nlohmann::json& report);

}  // namespace tecs::nodes
