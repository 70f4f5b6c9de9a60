#pragma once
// One way to read a whole file (a scenario, a planner's state, a run's summary): its bytes as
// a string, or an error that names the file and the reason.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tecs::core {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! The file's bytes. Throws FileError "PATH: cannot be opened: REASON" (or "cannot be read").
std::string read_text_file(const std::filesystem::path& path);

}  // namespace tecs::core
