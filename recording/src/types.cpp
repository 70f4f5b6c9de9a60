#include "tecs/recording/types.hpp"

#include "tecs/recording/format.hpp"

namespace tecs::recording {

Bytes to_bytes(std::string_view text) {
  const auto* p = reinterpret_cast<const std::byte*>(text.data());
  return {p, p + text.size()};
}

std::string to_string(std::span<const std::byte> bytes) { return {reinterpret_cast<const char*>(bytes.data()), bytes.size()}; }

std::string_view compression_name(Compression c) {
  switch (c) {
    case Compression::none:
      return "";
    case Compression::zstd:
      return "zstd";
    case Compression::lz4:
      return "lz4";
  }
  return "";
}

std::string Issue::to_string() const { return file + ": byte " + std::to_string(offset) + ": " + what; }

std::string_view opcode_name(std::uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::header:
      return "Header";
    case Opcode::footer:
      return "Footer";
    case Opcode::schema:
      return "Schema";
    case Opcode::channel:
      return "Channel";
    case Opcode::message:
      return "Message";
    case Opcode::chunk:
      return "Chunk";
    case Opcode::message_index:
      return "Message Index";
    case Opcode::chunk_index:
      return "Chunk Index";
    case Opcode::attachment:
      return "Attachment";
    case Opcode::attachment_index:
      return "Attachment Index";
    case Opcode::statistics:
      return "Statistics";
    case Opcode::metadata:
      return "Metadata";
    case Opcode::metadata_index:
      return "Metadata Index";
    case Opcode::summary_offset:
      return "Summary Offset";
    case Opcode::data_end:
      return "Data End";
  }
  return "unknown";
}

}  // namespace tecs::recording
