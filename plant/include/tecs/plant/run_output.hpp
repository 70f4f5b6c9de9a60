#pragma once
// The output folder of a standalone run (tecs sim): a CSV time series whose header names
// every column with its unit, and a JSON summary. Each CSV row is flushed as it is written,
// so a run that stops early leaves everything written so far readable.
//
//   DIR/timeseries.csv   time[s], tick, ..., station.sf_long[m/s^2], lower_tether.tension[N], ...
//   DIR/summary.json     scenario, timing, integrator statistics, initial equilibrium, extremes,
//                        terminator crossings of the CM (time and kind)

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tecs/core/scenario.hpp"
#include "tecs/plant/initial_state.hpp"
#include "tecs/plant/measurements.hpp"
#include "tecs/plant/ode.hpp"

namespace tecs::plant {

//! Column names (with units) of the time series for a scenario, in row order.
std::vector<std::string> timeseries_columns(const core::Scenario& scenario);

//! One row of values for those columns.
std::vector<double> timeseries_row(const Measurements& m);

class RunOutput {
 public:
  //! Creates DIR (and parents) and opens the CSV; throws naming the path on failure.
  RunOutput(const std::filesystem::path& dir, const core::Scenario& scenario);
  void write(const Measurements& m);
  //! Writes summary.json. wall_s is the run's wall-clock time [s]; extra: more keys (an object:
  //! `handovers`, by whoever drove the run), or null.
  void finish(const Measurements& last, const IntegratorStats& stats, const RadialEquilibrium& equilibrium, double wall_s,
              const std::string& status, const nlohmann::json* extra = nullptr);

  const std::filesystem::path& dir() const { return dir_; }
  std::int64_t rows() const { return rows_; }

 private:
  struct Extremes {
    double min = 0.0, max = 0.0;
  };
  std::filesystem::path dir_;
  core::Scenario scenario_;
  std::ofstream csv_;
  std::vector<std::string> columns_;
  std::vector<Extremes> extremes_;
  std::int64_t rows_ = 0;
  std::int64_t slack_samples_ = 0;
};

}  // namespace tecs::plant
