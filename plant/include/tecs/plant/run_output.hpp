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
#include <optional>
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
  //! Appends the row and flushes it; a row that cannot be written whole (a full disk) is cut
  //! off again and the error (std::runtime_error) names the file and the tick.
  void write(const Measurements& m);
  //! Writes summary.json, whole or not at all (core::write_text_file_atomically). wall_s is the run's wall-clock time [s]; extra: more keys (an object:
  //! `handovers`, by whoever drove the run), or null.
  void finish(const Measurements& last, const IntegratorStats& stats, const RadialEquilibrium& equilibrium, double wall_s,
              const std::string& status, const nlohmann::json* extra = nullptr);

  const std::filesystem::path& dir() const { return dir_; }
  std::int64_t rows() const { return rows_; }
  //! Why a row could not be written (a full disk), if one could not: the CSV ends at its last
  //! whole row.
  const std::optional<std::string>& write_error() const { return write_error_; }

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
  std::uint64_t complete_bytes_ = 0;  //!< [byte] the CSV up to its last whole row
  std::optional<std::string> write_error_;

  [[noreturn]] void cut_at_last_row(std::int64_t tick, const std::string& reason);
};

}  // namespace tecs::plant
