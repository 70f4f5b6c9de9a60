#pragma once
// One way to read a whole file (a scenario, a planner's state, a run's summary): its bytes as
// a string, or an error that names the file and the reason.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tecs::core {

class FileError : public std::runtime_error {
 public:
  FileError(const std::filesystem::path& path, bool opening, const std::string& reason)
      : std::runtime_error(path.string() + (opening ? ": cannot be opened: " : ": cannot be read: ") + reason),
        opening_(opening),
        reason_(reason) {}
  bool opening() const { return opening_; }              //!< it could not be opened (else: not read to its end)
  const std::string& reason() const { return reason_; }  //!< the system's word for why

 private:
  bool opening_;
  std::string reason_;
};

//! The file's bytes. Throws FileError "PATH: cannot be opened: REASON" (or "cannot be read").
std::string read_text_file(const std::filesystem::path& path);

}  // namespace tecs::core
