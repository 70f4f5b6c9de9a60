#include "tecs/analysis/output_folder_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"

namespace tecs::analysis {

namespace fs = std::filesystem;

namespace {
std::string read_text(const fs::path& path) {
  try {
    return core::read_text_file(path);
  } catch (const core::FileError& e) {
    throw RunDataError(e.what());
  }
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = line.find(sep, start);
    parts.push_back(line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

//! The scenario file as written, else relative to each folder above the run folder.
std::optional<fs::path> find_scenario_file(const fs::path& written, const fs::path& run_dir) {
  if (fs::is_regular_file(written)) return written;
  if (written.is_absolute()) return std::nullopt;
  for (fs::path dir = fs::absolute(run_dir); !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / written)) return dir / written;
    if (dir == dir.parent_path()) break;
  }
  return std::nullopt;
}

void read_summary(const fs::path& dir, RunData& run) {
  const fs::path path = dir / "summary.json";
  if (!fs::exists(path)) {
    run.notes.push_back(path.string() + " is missing (a run still going, or stopped hard): scenario and orbital rate unknown");
    return;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(path));
  } catch (const nlohmann::json::exception& e) {
    throw RunDataError(path.string() + ": not valid JSON: " + e.what());
  }
  try {
    if (j.contains("scenario")) {
      run.scenario_name = j.at("scenario").value("name", "");
      const std::string file = j.at("scenario").value("file", "");
      if (!file.empty()) run.scenario_file = file;
    }
    run.status = j.value("status", "");
    if (j.contains("initial_equilibrium") && j.at("initial_equilibrium").contains("rate_rad_per_s")) {
      run.orbital_rate_rad_per_s = j.at("initial_equilibrium").at("rate_rad_per_s").get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw RunDataError(path.string() + ": " + e.what());
  }
}

void load_scenario_of(const fs::path& dir, const std::optional<fs::path>& given, RunData& run) {
  std::optional<fs::path> file;
  if (given) {
    file = *given;  // an explicit file must load: errors are the user's to see
  } else if (run.scenario_file) {
    file = find_scenario_file(*run.scenario_file, dir);
    if (!file) {
      run.notes.push_back("scenario file " + *run.scenario_file + " (named in summary.json) not found from here or above " + dir.string() +
                          ": no masses, so distances are from the centre of mass, not the orbital centre");
      return;
    }
  } else {
    run.notes.emplace_back("no scenario file known: no masses, so distances are from the centre of mass, not the orbital centre");
    return;
  }
  core::Scenario sc;
  try {
    sc = core::load_scenario(file->string());
  } catch (const std::exception& e) {
    if (given) throw RunDataError(std::string("scenario: ") + e.what());
    run.notes.push_back(std::string("scenario file could not be read, so it is not used: ") + e.what());
    return;
  }
  if (!run.scenario_name.empty() && sc.name != run.scenario_name) {
    const std::string msg = file->string() + " is scenario \"" + sc.name + "\", but the run is \"" + run.scenario_name + "\"";
    if (given) throw RunDataError(msg);
    run.notes.push_back(msg + ": not used");
    return;
  }
  if (run.scenario_name.empty()) run.scenario_name = sc.name;
  run.scenario_file = file->string();
  run.scenario = std::move(sc);
}
}  // namespace

void parse_timeseries_csv(const std::string& text, const std::string& source, RunData& run) {
  std::vector<std::string_view> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) {
    lines.pop_back();  // the newline that ends the last row
  } else if (lines.size() > 1) {
    run.notes.push_back(source + ": line " + std::to_string(lines.size()) + " has no newline (the run stopped while writing it): dropped");
    lines.pop_back();
  }
  if (lines.empty() || lines.front().empty()) throw RunDataError(source + ":1: no header line");
  for (const auto name : split(lines.front(), ',')) run.column_names.emplace_back(name);
  std::set<std::string> seen;
  for (std::size_t c = 0; c < run.column_names.size(); ++c) {
    if (run.column_names[c].empty()) throw RunDataError(source + ":1: column " + std::to_string(c + 1) + " has no name");
    if (!seen.insert(run.column_names[c]).second) {
      throw RunDataError(source + ":1: column \"" + run.column_names[c] + "\" appears twice");
    }
  }
  const std::size_t ncol = run.column_names.size();
  run.columns.assign(ncol, {});
  for (auto& c : run.columns) c.reserve(lines.size() - 1);
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const auto fields = split(lines[l], ',');
    const std::string where = source + ":" + std::to_string(l + 1);
    if (fields.size() != ncol) {
      throw RunDataError(where + ": " + std::to_string(fields.size()) + " values, the header has " + std::to_string(ncol));
    }
    for (std::size_t c = 0; c < ncol; ++c) {
      double v = 0.0;
      const auto f = fields[c];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
        throw RunDataError(where + ": column " + std::to_string(c + 1) + " (" + run.column_names[c] + "): \"" + std::string(f) +
                           "\" is not a number");
      }
      if (!std::isfinite(v)) {
        throw RunDataError(where + ": column " + std::to_string(c + 1) + " (" + run.column_names[c] + "): \"" + std::string(f) +
                           "\" is not finite");
      }
      run.columns[c].push_back(v);
    }
  }
}

bool OutputFolderReader::accepts(const fs::path& path) const { return fs::is_directory(path) && fs::exists(path / "timeseries.csv"); }

RunData OutputFolderReader::read(const fs::path& dir, const std::optional<fs::path>& scenario_file) const {
  RunData run;
  const fs::path csv = dir / "timeseries.csv";
  run.source = csv.string();
  read_summary(dir, run);
  parse_timeseries_csv(read_text(csv), run.source, run);
  if (run.rows() == 0) throw RunDataError(run.source + ": a header and no rows");
  run.time_s();  // a run without time[s] is refused here, naming the file
  load_scenario_of(dir, scenario_file, run);
  if (run.scenario_name.empty()) run.scenario_name = fs::absolute(dir).filename().string();
  return run;
}

}  // namespace tecs::analysis
