#pragma once
// Shared by the multi-host tests (multihost_test.cpp, lossy_links_test.cpp): the shipped hosts
// file, and whether this process may make network namespaces (root).

#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "process_helpers.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {

inline const std::string kTecs = (bin_dir() / "tecs").string();
inline const std::string kHosts = (tecs::testing::source_dir() / "scenarios" / "hosts" / "three_hosts.yaml").string();

inline nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_text(p)); }

inline std::string command_output(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

inline bool can_make_namespaces() { return std::system("unshare --net true 2> /dev/null") == 0; }

}  // namespace tecs::testing
