#pragma once
// POSIX file access for the writer (write everything or throw) and the reader (pread at an
// offset; a file is never memory-mapped, so a file that shrinks under us cannot SIGBUS).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace tecs::recording::detail {

class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path);  //!< creates or truncates; throws RecordingError
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  void write(std::span<const std::byte> bytes);  //!< all of it, or throws RecordingError
  //! Cuts the file to `size` bytes and writes on from there (what a failed write left beyond
  //! it goes). Throws RecordingError.
  void truncate(std::uint64_t size);
  void sync();
  void close();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

class InputFile {
 public:
  explicit InputFile(const std::filesystem::path& path);  //!< throws RecordingError
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  std::uint64_t size() const { return size_; }
  //! Reads [offset, offset + n) into `out` (resized to n); the caller has checked the range
  //! against size(). Throws RecordingError if the system cannot read it.
  void read(std::uint64_t offset, std::uint64_t n, std::vector<std::byte>& out) const;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace tecs::recording::detail
