#include "tecs/sweep/sweep_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>
#include <system_error>

#include "tecs/core/text_file.hpp"

namespace tecs::sweep {

namespace fs = std::filesystem;

namespace {
nlohmann::json read_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(core::read_text_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  } catch (const core::FileError& e) {
    throw std::runtime_error(e.what());
  }
}

const char* mode_name(SweepMode m) { return m == SweepMode::grid ? "grid" : "random"; }

//! A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = fs::path(path).concat(".part-" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string() + ": " + std::generic_category().message(errno));
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string() + ": " + ec.message());
}

SweepFolder::SweepFolder(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_ / "cases", ec);
  if (ec) throw std::runtime_error("cannot create sweep folder " + (dir_ / "cases").string() + ": " + ec.message());
}

namespace {
//! NNNNN.EXT: the case index, five digits at least, so that names sort like the cases.
std::string case_file_name(std::size_t index, const char* extension) {
  char b[48];
  std::snprintf(b, sizeof b, "%05zu.%s", index, extension);
  return b;
}
}  // namespace

fs::path SweepFolder::case_scenario_path(std::size_t index) const { return dir_ / "cases" / case_file_name(index, "yaml"); }
fs::path SweepFolder::case_result_path(std::size_t index) const { return dir_ / "cases" / case_file_name(index, "json"); }

void SweepFolder::write_description(const SweepFile& sweep) const {
  nlohmann::json j;
  j["name"] = sweep.name;
  j["description"] = sweep.description;
  j["sweep_file"] = fs::absolute(sweep.path).lexically_normal().string();
  j["base_scenario"] = fs::absolute(sweep.base_scenario).lexically_normal().string();
  j["mode"] = mode_name(sweep.mode);
  if (sweep.mode == SweepMode::random) {
    j["seed"] = sweep.seed;
    j["samples"] = sweep.samples;
  }
  j["cases"] = case_count(sweep);
  nlohmann::json keys = nlohmann::json::array();
  for (const Axis& a : sweep.axes) keys.push_back(a.key);
  j["keys"] = keys;
  write_file_atomically(dir_ / "sweep.json", j.dump(2) + "\n");
}

nlohmann::json SweepFolder::read_description() const {
  const fs::path path = dir_ / "sweep.json";
  if (!fs::exists(path)) throw std::runtime_error(path.string() + " is missing: " + dir_.string() + " is not a sweep's folder");
  nlohmann::json j = read_json(path);
  for (const char* field : {"name", "cases", "keys"}) {
    if (!j.contains(field)) throw std::runtime_error(path.string() + ": no field " + std::string(field));
  }
  return j;
}

std::optional<CaseResult> SweepFolder::finished(const SweepCase& c) const {
  const fs::path path = case_result_path(c.index);
  if (!fs::exists(path)) return std::nullopt;
  try {
    CaseResult r = case_result_from_json(read_json(path), path.string());
    if (r.index == c.index && r.settings == c.settings) return r;
  } catch (const std::runtime_error&) {
    // A result from another program or damaged by hand: the case runs again and replaces it.
  }
  return std::nullopt;
}

void SweepFolder::write_case_scenario(std::size_t index, const std::string& yaml) const {
  write_file_atomically(case_scenario_path(index), yaml);
}

void SweepFolder::write_result(const CaseResult& r) const { write_file_atomically(case_result_path(r.index), to_json(r).dump(2) + "\n"); }

Collected read_results(const fs::path& dir, const std::vector<SweepCase>* plan) {
  const SweepFolder folder(dir);
  const nlohmann::json description = folder.read_description();
  Collected c;
  std::size_t n = 0;
  try {
    n = description.at("cases").get<std::size_t>();
    c.keys = description.at("keys").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error((dir / "sweep.json").string() + ": " + e.what());
  }
  for (std::size_t i = 0; i < n; ++i) {
    const fs::path path = folder.case_result_path(i);
    if (!fs::exists(path)) {
      CaseResult missing;
      missing.index = i;
      missing.status = "missing";
      if (plan && i < plan->size()) missing.settings = (*plan)[i].settings;
      c.cases.push_back(missing);
      ++c.missing;
      continue;
    }
    c.cases.push_back(case_result_from_json(read_json(path), path.string()));
    if (c.cases.back().index != i) throw std::runtime_error(path.string() + ": holds case " + std::to_string(c.cases.back().index));
    ++(c.cases.back().completed() ? c.completed : c.not_completed);
  }
  return c;
}

void write_results(const fs::path& dir, const Collected& c) {
  std::ostringstream csv;
  csv << "index";
  for (const std::string& k : c.keys) csv << ',' << csv_field(k);
  csv << ",status";
  for (const std::string& col : result_columns()) csv << ',' << col;
  csv << '\n';
  nlohmann::json rows = nlohmann::json::array();
  for (const CaseResult& r : c.cases) {
    csv << r.index;
    for (std::size_t k = 0; k < c.keys.size(); ++k) csv << ',' << csv_field(k < r.settings.size() ? r.settings[k].value : "");
    csv << ',' << csv_field(r.status);
    for (const std::string& col : result_columns()) csv << ',' << result_cell(r, col);
    csv << '\n';
    rows.push_back(to_json(r));
  }
  nlohmann::json j;
  j["sweep"] = SweepFolder(dir).read_description();
  j["completed"] = c.completed;
  j["not_completed"] = c.not_completed;
  j["missing"] = c.missing;
  j["cases"] = rows;
  write_file_atomically(dir / "results.csv", csv.str());
  write_file_atomically(dir / "results.json", j.dump(2) + "\n");
}

}  // namespace tecs::sweep
