#pragma once
// A test's own folder under the build tree's test_output, and reading a file back whole.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include "tree_paths.hpp"

namespace tecs::testing {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

//! A new, empty folder under the build tree's test_output.
inline std::filesystem::path fresh_test_dir(const std::string& name) {
  std::filesystem::path d = tecs::testing::binary_dir() / "test_output" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace tecs::testing
