#include "tecs/analysis/run_data.hpp"

#include <cmath>

#include "tecs/analysis/output_folder_reader.hpp"

namespace tecs::analysis {

namespace {
//! "station.sf_front[m/s^2]" -> {"station.sf_front", "m/s^2"}; a name without [unit] -> {name, ""}.
std::pair<std::string_view, std::string_view> split_unit(std::string_view name) {
  const auto open = name.rfind('[');
  if (open == std::string_view::npos || name.back() != ']') return {name, {}};
  return {name.substr(0, open), name.substr(open + 1, name.size() - open - 2)};
}
}  // namespace

bool RunData::has(std::string_view quantity) const {
  for (const auto& n : column_names) {
    if (split_unit(n).first == quantity) return true;
  }
  return false;
}

const std::vector<double>& RunData::column(std::string_view quantity, std::string_view unit) const {
  for (std::size_t i = 0; i < column_names.size(); ++i) {
    const auto [q, u] = split_unit(column_names[i]);
    if (q != quantity) continue;
    if (u != unit) {
      throw RunDataError(source + ": column \"" + column_names[i] + "\" is in [" + std::string(u) + "], the analysis needs [" +
                         std::string(unit) + "]");
    }
    return columns[i];
  }
  // List what there is for the same prefix (body or segment), to show what the run does have.
  const std::string_view prefix = quantity.substr(0, quantity.find('.'));
  std::string same;
  for (const auto& n : column_names) {
    if (n.rfind(std::string(prefix) + ".", 0) == 0) same += (same.empty() ? "" : ", ") + n;
  }
  throw RunDataError(source + ": no column \"" + std::string(quantity) + "[" + std::string(unit) + "]\"" +
                     (same.empty() ? " (and no column for \"" + std::string(prefix) + "\" at all)"
                                   : " (columns for \"" + std::string(prefix) + "\": " + same + ")"));
}

double RunData::sample_interval_s() const {
  const auto& t = time_s();
  if (t.size() < 2) throw RunDataError(source + ": " + std::to_string(t.size()) + " row(s): a spectrum needs a time series");
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    if (!(std::abs(step - dt) <= 1e-6 * std::abs(dt)) || !(dt > 0.0)) {
      throw RunDataError(source + ": data row " + std::to_string(i + 1) + " (time " + std::to_string(t[i]) + " s): time step " +
                         std::to_string(step) + " s differs from the run's mean step " + std::to_string(dt) +
                         " s; the spectra need uniformly sampled rows");
    }
  }
  return dt;
}

std::vector<std::unique_ptr<RunReader>> run_readers() {
  std::vector<std::unique_ptr<RunReader>> readers;
  readers.push_back(std::make_unique<OutputFolderReader>());
  return readers;
}

RunData read_run(const std::filesystem::path& path, const std::optional<std::filesystem::path>& scenario_file,
                 const std::vector<std::shared_ptr<const RunReader>>& more) {
  if (!std::filesystem::exists(path)) throw RunDataError(path.string() + ": no such file or folder");
  std::vector<std::shared_ptr<const RunReader>> readers = more;
  for (auto& r : run_readers()) readers.push_back(std::move(r));
  for (const auto& r : readers) {
    if (r->accepts(path)) return r->read(path, scenario_file);
  }
  std::string kinds;
  for (const auto& r : readers) kinds += "\n  " + r->kind();
  throw RunDataError(path.string() + ": not a run this reader can read; it reads:" + kinds);
}

}  // namespace tecs::analysis
