#pragma once
// For the tests that run `tecs sweep`: a small sweep file of the paper's crawl written into the
// test's folder, and a sweep folder's rows read back.
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_support.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {

//! DIR/NAME.yaml: the paper's crawl over `axes` (YAML list items, indented two spaces), sampled
//! every 10 s.
inline fs::path write_sweep_file(const fs::path& dir, const std::string& name, const std::string& axes) {
  fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nbase: " << tecs::testing::source_dir().string()
                      << "/scenarios/crawl_1km_to_5km.yaml\naxes:\n"
                      << axes << "  - key: simulation.output_interval_s\n    values: [10]\n";
  return path;
}

//! The 2 x 2 grid the command tests sweep: the law's rate and shape around the paper's.
inline const char* kAlphaGammaAxes =
    "  - key: maneuver.alpha_per_s\n    values: [1.0e-3, 1.4e-3]\n"
    "  - key: maneuver.gamma\n    values: [2, 4]\n";

//! DIR/results.json's cases, each without its wall time (the one field two runs may differ in).
inline std::vector<nlohmann::json> rows_without_wall_time(const fs::path& dir) {
  const auto j = nlohmann::json::parse(read_text(dir / "results.json"));
  std::vector<nlohmann::json> rows;
  for (auto row : j.at("cases")) {
    row.erase("wall_time_s");
    rows.push_back(row);
  }
  return rows;
}

}  // namespace tecs::testing
