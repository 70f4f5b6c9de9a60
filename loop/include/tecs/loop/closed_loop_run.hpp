#pragma once
// A whole closed-loop run into an output folder (timeseries.csv, summary.json), as `tecs run`
// writes it but without its progress line and signal handling: for studies and tests that then
// read the folder with tecs::analysis.

#include <filesystem>
#include <optional>
#include <string>

#include "tecs/core/scenario.hpp"

namespace tecs::loop {

//! Runs `scenario` to its end with the reel controller `controller_name` (the scenario's when
//! none) and writes every output interval to `dir`. Returns the wall time of the loop [s].
double run_closed_loop_to_folder(const core::Scenario& scenario, const std::filesystem::path& dir,
                                 const std::optional<std::string>& controller_name = std::nullopt);

}  // namespace tecs::loop
