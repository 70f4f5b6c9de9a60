#pragma once
// The folders of the tree a test was built in, found when it runs: its binary is BUILD/bin/NAME,
// and BUILD/CMakeCache.txt names the source folder. No absolute path is compiled into a test,
// so the compiler cache (CMakeLists.txt, TECS_CCACHE) serves a test's unit to every clone.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace tecs::testing {

//! BUILD: the folder above the one holding this test's binary.
inline const std::filesystem::path& binary_dir() {
  static const std::filesystem::path dir = std::filesystem::canonical("/proc/self/exe").parent_path().parent_path();
  return dir;
}

//! The source folder, as BUILD/CMakeCache.txt records it (CMAKE_HOME_DIRECTORY).
inline const std::filesystem::path& source_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path cache = binary_dir() / "CMakeCache.txt";
    std::ifstream in(cache);
    const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
    for (std::string line; std::getline(in, line);) {
      if (line.rfind(key, 0) == 0) return std::filesystem::path(line.substr(key.size()));
    }
    throw std::runtime_error(cache.string() + ": no CMAKE_HOME_DIRECTORY line (is this test binary in BUILD/bin?)");
  }();
  return dir;
}

//! BUILD/bin/tecs, the command the tests run.
inline std::filesystem::path tecs_exe() { return binary_dir() / "bin" / "tecs"; }

}  // namespace tecs::testing
