#pragma once
// A sweep's output folder. Every case is a file of its own, written whole or not at all
// (written beside, then renamed), so a sweep killed at any moment resumes where it was, and
// the tasks of a cluster job write into one folder without a lock:
//
//   DIR/sweep.json          what the sweep is: name, sweep file, base scenario, mode, seed,
//                           number of cases, the swept keys
//   DIR/cases/NNNNN.yaml    case NNNNN's scenario (run it alone: tecs run DIR/cases/NNNNN.yaml)
//   DIR/cases/NNNNN.json    its result (case_result.hpp)
//   DIR/results.csv, .json  every case in index order (collect): the inputs, the status, the
//                           figures; a case with no result file is a row with status "missing"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tecs/sweep/case_result.hpp"
#include "tecs/sweep/sweep_file.hpp"

namespace tecs::sweep {

class SweepFolder {
 public:
  //! Creates DIR and DIR/cases when absent; throws std::runtime_error naming the path.
  explicit SweepFolder(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path case_scenario_path(std::size_t index) const;
  std::filesystem::path case_result_path(std::size_t index) const;

  //! Writes DIR/sweep.json for `sweep` (atomically: tasks of a job may write it together).
  void write_description(const SweepFile& sweep) const;
  //! Reads DIR/sweep.json; throws std::runtime_error naming the file and the field.
  nlohmann::json read_description() const;

  //! The case's result when it is already there for the same settings (resume), else nullopt.
  std::optional<CaseResult> finished(const SweepCase& c) const;
  void write_case_scenario(std::size_t index, const std::string& yaml) const;
  void write_result(const CaseResult& r) const;

 private:
  std::filesystem::path dir_;
};

struct Collected {
  std::vector<std::string> keys;  //!< the swept keys, in axis order
  std::vector<CaseResult> cases;  //!< index order; status "missing" for a case without a result
  std::size_t completed = 0, not_completed = 0, missing = 0;
};

//! Reads every case of the sweep in `dir` (its sweep.json says how many). `plan`, when given
//! (the sweep file's cases), fills in the inputs of the missing ones.
Collected read_results(const std::filesystem::path& dir, const std::vector<SweepCase>* plan = nullptr);
//! Writes DIR/results.csv and DIR/results.json from `c`.
void write_results(const std::filesystem::path& dir, const Collected& c);

//! Writes `text` to `path` whole or not at all (a temporary beside it, then rename). Throws
//! std::runtime_error naming the path and the system's reason.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace tecs::sweep
