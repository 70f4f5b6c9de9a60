#pragma once
// For the analysis tests that need a real run: a short copy of a shipped scenario, run by the
// `tecs` executable into a test folder, and `tecs` itself run with arguments.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "test_output_dir.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {

namespace fs = std::filesystem;

//! Runs `tecs ARGS` (the executable this build made), output to LOG; returns the exit status.
inline int run_tecs(const std::string& args, const fs::path& log) {
  const std::string command =
      "timeout -k 30 300 " + tecs::testing::tecs_exe().string() + " " + args + " > " + log.string() + " 2>&1";  // bounded
  return WEXITSTATUS(std::system(command.c_str()));
}

//! Copies scenarios/NAME.yaml into DIR with simulation.KEY replaced, e.g. {"duration_s", "16845"}.
inline fs::path short_scenario(const fs::path& dir, const std::string& name,
                               const std::vector<std::pair<std::string, std::string>>& simulation) {
  std::string yaml = read_text(tecs::testing::source_dir() / "scenarios" / (name + ".yaml"));
  const auto section = yaml.find("\nsimulation:");
  for (const auto& [key, value] : simulation) {
    const auto at = yaml.find("  " + key + ":", section);
    if (section == std::string::npos || at == std::string::npos) throw std::runtime_error(name + ".yaml: no simulation." + key);
    yaml.replace(at, yaml.find('\n', at) - at, "  " + key + ": " + value);
  }
  fs::path out = dir / (name + "_short.yaml");
  std::ofstream(out) << yaml;
  return out;
}

}  // namespace tecs::testing
