#pragma once
// The MCAP records we write and read, field by field as the specification lays them out.
// write_* append a whole record (opcode, length, content); parse_* read a record's content
// (what follows the 9-byte prefix) and throw FormatError naming the field that does not fit.
// Fields a newer writer appends to a record are ignored, as the spec asks.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "byte_io.hpp"
#include "tecs/recording/types.hpp"

namespace tecs::recording::detail {

struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

//! A Chunk record's fields before its records, and where the records are in the content.
struct ChunkHeader {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t records_at = 0;  //!< [byte] offset of the records within the content
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> entries;  //!< (log_time, offset in uncompressed chunk)
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

//! The fixed part of a Message record (its data is the rest of the content).
struct MessageHeader {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
};
inline constexpr std::uint64_t kMessageHeaderBytes = 2 + 4 + 8 + 8;
//! The fixed part of a Chunk's content before the compression string.
inline constexpr std::uint64_t kChunkFixedBytes = 8 + 8 + 8 + 4;

void write_header(ByteWriter& w, const Header& h);
void write_footer(ByteWriter& w, const Footer& f);
void write_schema(ByteWriter& w, const Schema& s);
void write_channel(ByteWriter& w, const Channel& c);
void write_message(ByteWriter& w, const MessageHeader& m, std::span<const std::byte> data);
void write_message_index(ByteWriter& w, std::uint16_t channel_id, std::span<const std::pair<std::uint64_t, std::uint64_t>> entries);
void write_chunk_index(ByteWriter& w, const ChunkIndex& c);
void write_statistics(ByteWriter& w, const Statistics& s);
void write_summary_offset(ByteWriter& w, const SummaryOffset& s);
void write_data_end(ByteWriter& w, std::uint32_t data_section_crc);

Header parse_header(std::span<const std::byte> content);
Footer parse_footer(std::span<const std::byte> content);
Schema parse_schema(std::span<const std::byte> content);
Channel parse_channel(std::span<const std::byte> content);
MessageHeader parse_message_header(std::span<const std::byte> content);
//! Parses the chunk's header from `prefix` (the whole content or its first bytes) and checks
//! that its records field fits in the `content_length` bytes of the whole content.
ChunkHeader parse_chunk_header(std::span<const std::byte> prefix, std::uint64_t content_length);
MessageIndex parse_message_index(std::span<const std::byte> content);
ChunkIndex parse_chunk_index(std::span<const std::byte> content);
Statistics parse_statistics(std::span<const std::byte> content);
SummaryOffset parse_summary_offset(std::span<const std::byte> content);
std::uint32_t parse_data_end(std::span<const std::byte> content);

}  // namespace tecs::recording::detail
