#pragma once
// What the analysis reads from a run, whatever stored it: the time series (one column per
// quantity, named with its unit as in `station.sf_front[m/s^2]`), the scenario that ran, and
// a few facts of the run. A RunReader turns one kind of storage into RunData; read_run() picks
// the reader that accepts the path: the output folder of `tecs sim`, `tecs run` or `tecs launch`
// (output_folder_reader.hpp), or one given by the caller (`tecs analyze` gives its MCAP
// recording reader, apps/tecs/mcap_run_reader.hpp, which needs the recording libraries this
// one does not link).

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tecs/core/scenario.hpp"

namespace tecs::analysis {

//! A run that cannot be analysed: what() names the file (and line, column) that is wrong.
class RunDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunData {
  std::string source;         //!< what was read, for messages (e.g. "out/sk/timeseries.csv")
  std::string scenario_name;  //!< the run's scenario name
  //! The scenario that ran, when it could be found: masses (for the orbital centre) and orbit.
  std::optional<core::Scenario> scenario;
  std::optional<std::string> scenario_file;      //!< where it was read from
  std::optional<double> orbital_rate_rad_per_s;  //!< the run's initial orbital rate, if recorded
  std::string status;                            //!< "completed", "interrupted ...", or "" if unknown
  std::vector<std::string> notes;                //!< what the reader had to work around
  std::vector<std::string> column_names;         //!< with units, in stored order
  std::vector<std::vector<double>> columns;      //!< columns[i][row]

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  //! Whether a column for `quantity` (the name without its unit) exists, in any unit.
  bool has(std::string_view quantity) const;
  //! The column `quantity[unit]`. Throws RunDataError naming the source and the column when it
  //! is missing (listing what there is for the same body) or stored in another unit.
  const std::vector<double>& column(std::string_view quantity, std::string_view unit) const;
  //! The time column `time[s]`.
  const std::vector<double>& time_s() const { return column("time", "s"); }
  //! The uniform sample interval [s]; throws naming the row where the step differs by more
  //! than 1e-6 relative (spectra need uniform sampling) or when there are fewer than 2 rows.
  double sample_interval_s() const;
};

//! One way a run can be stored.
class RunReader {
 public:
  virtual ~RunReader() = default;
  virtual std::string kind() const = 0;  //!< e.g. "output folder"
  //! Whether this reader is for `path` (by its shape: a folder holding timeseries.csv, a .mcap file).
  virtual bool accepts(const std::filesystem::path& path) const = 0;
  //! Reads the run. `scenario_file`, when given, is used instead of the one the run names.
  virtual RunData read(const std::filesystem::path& path, const std::optional<std::filesystem::path>& scenario_file) const = 0;
};

//! The readers this build has, in the order they are tried.
std::vector<std::unique_ptr<RunReader>> run_readers();

//! Reads the run at `path` with the first reader that accepts it (`more` first, then
//! run_readers()); throws RunDataError naming the path and what kinds of run can be read when
//! none does.
RunData read_run(const std::filesystem::path& path, const std::optional<std::filesystem::path>& scenario_file = std::nullopt,
                 const std::vector<std::shared_ptr<const RunReader>>& more = {});

}  // namespace tecs::analysis
