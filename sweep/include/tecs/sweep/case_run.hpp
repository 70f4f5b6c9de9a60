#pragma once
// Runs one case in process: the closed loop of `tecs run` (tecs::loop::ClosedLoop), its samples
// kept in memory at the scenario's output interval (the rows `tecs run` writes to
// timeseries.csv), then the crawl's figures of merit from them (case_result.hpp). Nothing is
// written: a sweep keeps one row per case.

#include <cstddef>
#include <vector>

#include "tecs/analysis/run_data.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/sweep/case_result.hpp"

namespace tecs::sweep {

//! Runs the scenario to its end. Never throws for the run itself: a run that stops (a limit
//! reached, a state that is no longer finite) gives status "failed: WHY" and the figures of
//! what it ran.
CaseResult run_case(const core::Scenario& scenario, std::size_t index, const std::vector<Setting>& settings);

//! The figures of merit of a run (its scenario must be known, with a crawler and a maneuver):
//! what run_case computes from its samples, here from any RunData (e.g. a `tecs run` folder,
//! read with tecs::analysis::read_run). Throws analysis::RunDataError naming what is missing.
void crawl_figures(const analysis::RunData& run, CaseResult& result);

}  // namespace tecs::sweep
