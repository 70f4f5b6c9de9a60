#include "file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "tecs/recording/types.hpp"

namespace tecs::recording::detail {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* doing) {
  throw RecordingError(path.string() + ": cannot " + doing + ": " + std::generic_category().message(errno));
}

}  // namespace

OutputFile::OutputFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path_, "create the file");
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::span<const std::byte> bytes) {
  const std::byte* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path_, "write");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void OutputFile::truncate(std::uint64_t size) {
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) fail(path_, "truncate the file");
  if (::lseek(fd_, static_cast<off_t>(size), SEEK_SET) < 0) fail(path_, "seek");
}

void OutputFile::sync() {
  if (::fdatasync(fd_) != 0) fail(path_, "sync");
}

void OutputFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(path_, "close");
}

InputFile::InputFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) fail(path_, "open");
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    ::close(fd_);
    fail(path_, "stat");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw RecordingError(path_.string() + ": not a regular file");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void InputFile::read(std::uint64_t offset, std::uint64_t n, std::vector<std::byte>& out) const {
  out.resize(static_cast<std::size_t>(n));
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, out.data() + done, static_cast<std::size_t>(n) - done, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      fail(path_, "read");
    }
    if (got == 0) {
      throw RecordingError(path_.string() + ": file shrank while being read (at byte " + std::to_string(offset + done) + ")");
    }
    done += static_cast<std::size_t>(got);
  }
}

}  // namespace tecs::recording::detail
