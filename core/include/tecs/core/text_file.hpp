#pragma once
// One way to read a whole file (a scenario, a planner's state, a run's summary): its bytes as
// a string, or an error that names the file and the reason; and one way to write a file that
// another process may read while it is written (launch.json, a planner's state).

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

//! Writes the text whole to PATH.new, then renames it over PATH, so that a reader sees the old
//! file or the new one, never a part. Throws std::runtime_error "PATH.new: cannot be written:
//! REASON" (PATH.new removed, PATH as it was) or "PATH: cannot be replaced: REASON".
void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace tecs::core
