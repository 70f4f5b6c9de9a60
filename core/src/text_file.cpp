#include "tecs/core/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace tecs::core {

std::string read_text_file(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw FileError(path, true, std::generic_category().message(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
  if (std::ferror(file.get())) throw FileError(path, false, std::generic_category().message(errno));
  return text;
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".new";
  {
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(tmp.c_str(), "wb"), &std::fclose);
    if (!file || std::fwrite(text.data(), 1, text.size(), file.get()) != text.size() || std::fflush(file.get()) != 0) {
      const std::string reason = std::generic_category().message(errno);
      std::remove(tmp.c_str());  // nothing half-written left beside PATH (a full disk)
      throw std::runtime_error(tmp.string() + ": cannot be written: " + reason + " (" + path.string() + " left as it was)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(path.string() + ": cannot be replaced: " + std::generic_category().message(errno));
  }
}

}  // namespace tecs::core
