// The MCAP reader on any bytes, both ways it reads: by the summary (indexed, when the footer
// and summary hold), and record by record (the scan of a file without them: the same bytes
// with the trailing magic cut, so that the footer is never found). Every message is read and
// the file verified. The reader reports what is wrong as issues and never throws for content;
// a RecordingError (the file cannot be read at all) is the only exception allowed. Any other,
// a crash, a hang or an allocation past libFuzzer's limit is a finding.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_input.hpp"
#include "tecs/recording/mcap_reader.hpp"

namespace {
void read_all(const std::filesystem::path& path) {
  try {
    tecs::recording::McapReader reader(path);
    tecs::recording::MessageFilter by_file;
    by_file.order = tecs::recording::MessageOrder::file;
    reader.for_each_message(by_file, [](const tecs::recording::MessageView&) {});
    reader.read_messages();  // log-time order
    reader.verify();
  } catch (const tecs::recording::RecordingError&) {
  }
}

void write(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("tecs-mcap-fuzz-" + std::to_string(::getpid()) + ".mcap");
  write(path, data, size);
  read_all(path);
  if (size > 8) {
    write(path, data, size - 8);  // no trailing magic: the scan
    read_all(path);
  }
  return 0;
}
