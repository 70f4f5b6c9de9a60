#pragma once
// What the launch tests read of a running launch: its JSON files, and its launch.json once the
// run is under way (the nodes' pids, their command lines).

#include <cstddef>

#include <nlohmann/json.hpp>

#include "process_helpers.hpp"

namespace tecs::testing {

inline nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_text(p)); }

//! Waits (60 s at most) until the launch in dir/stack has written more than `rows` rows; its
//! launch.json then.
inline nlohmann::json running(const fs::path& dir, std::size_t rows) {
  const fs::path csv = dir / "stack/timeseries.csv";
  EXPECT_TRUE(eventually([&] { return fs::exists(dir / "stack/launch.json") && fs::exists(csv) && line_count(csv) > rows; }, 60.0));
  return read_json(dir / "stack/launch.json");
}

}  // namespace tecs::testing
