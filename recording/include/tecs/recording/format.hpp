#pragma once
// The constants of the MCAP format (major version 0), from the public specification:
// the magic that opens and closes a file, and the record opcodes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tecs::recording {

//! 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n', at the start and at the end of every file.
inline constexpr std::array<std::byte, 8> kMagic = {std::byte{0x89}, std::byte{'M'}, std::byte{'C'},  std::byte{'A'},
                                                    std::byte{'P'},  std::byte{'0'}, std::byte{'\r'}, std::byte{'\n'}};

//! Every record: <opcode:uint8><content length:uint64><content>.
inline constexpr std::size_t kRecordPrefixBytes = 9;
//! Footer content: summary_start, summary_offset_start (uint64), summary_crc (uint32).
inline constexpr std::size_t kFooterContentBytes = 20;
//! What closes every file: the Footer record and the magic.
inline constexpr std::size_t kTrailerBytes = kRecordPrefixBytes + kFooterContentBytes + kMagic.size();

enum class Opcode : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

//! "Chunk", "Message Index", ...; "unknown" for opcodes the spec does not define.
std::string_view opcode_name(std::uint8_t opcode);

}  // namespace tecs::recording
