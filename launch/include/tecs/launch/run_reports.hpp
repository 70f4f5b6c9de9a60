#pragma once
// What the launcher reads of a run's files when it is over: every node's rate-group report
// gathered into rate_group.json (`nodes`), the plant's handovers for launch.json, whether the
// recording lost samples, and real time's health a line per rate group.

#include <filesystem>

#include <nlohmann/json.hpp>

namespace tecs::launch {

//! Every node's health report (OUT/rate_groups/NODE.json) into OUT/rate_group.json, under `nodes`.
//! False (logged) when rate_group.json could not be written (a full disk).
bool gather_rate_groups(const std::filesystem::path& out);
//! Why a run exited with the lost-data status, from what its folder holds.
std::string lost_data_reason(const std::filesystem::path& out);
//! The plant's record of its handovers (rate_group.json `handovers`); [] when there is none.
nlohmann::json handovers_of(const std::filesystem::path& rate_group);
//! Whether OUT/recording.json counts lost samples.
bool recording_lost(const std::filesystem::path& out);
//! After a real-time run: each rate group's health from rate_group.json, a line each, and where
//! late commands or slips came from on a VM, if the pollers were not on.
void report_real_time(const std::filesystem::path& rate_group, bool idle_poll);

}  // namespace tecs::launch
