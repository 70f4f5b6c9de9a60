#include "records.hpp"

namespace tecs::recording::detail {

void write_header(ByteWriter& w, const Header& h) {
  const auto at = w.begin_record(Opcode::header);
  w.string(h.profile);
  w.string(h.library);
  w.end_record(at);
}

void write_footer(ByteWriter& w, const Footer& f) {
  const auto at = w.begin_record(Opcode::footer);
  w.u64(f.summary_start);
  w.u64(f.summary_offset_start);
  w.u32(f.summary_crc);
  w.end_record(at);
}

void write_schema(ByteWriter& w, const Schema& s) {
  const auto at = w.begin_record(Opcode::schema);
  w.u16(s.id);
  w.string(s.name);
  w.string(s.encoding);
  w.bytes32(s.data);
  w.end_record(at);
}

void write_channel(ByteWriter& w, const Channel& c) {
  const auto at = w.begin_record(Opcode::channel);
  w.u16(c.id);
  w.u16(c.schema_id);
  w.string(c.topic);
  w.string(c.message_encoding);
  w.string_map(c.metadata);
  w.end_record(at);
}

void write_message(ByteWriter& w, const MessageHeader& m, std::span<const std::byte> data) {
  w.u8(static_cast<std::uint8_t>(Opcode::message));
  w.u64(kMessageHeaderBytes + data.size());
  w.u16(m.channel_id);
  w.u32(m.sequence);
  w.u64(m.log_time);
  w.u64(m.publish_time);
  w.raw(data);
}

void write_message_index(ByteWriter& w, std::uint16_t channel_id, std::span<const std::pair<std::uint64_t, std::uint64_t>> entries) {
  const auto at = w.begin_record(Opcode::message_index);
  w.u16(channel_id);
  w.u32(static_cast<std::uint32_t>(entries.size() * 16));
  for (const auto& [time, offset] : entries) {
    w.u64(time);
    w.u64(offset);
  }
  w.end_record(at);
}

void write_chunk_index(ByteWriter& w, const ChunkIndex& c) {
  const auto at = w.begin_record(Opcode::chunk_index);
  w.u64(c.message_start_time);
  w.u64(c.message_end_time);
  w.u64(c.chunk_start_offset);
  w.u64(c.chunk_length);
  w.u32(static_cast<std::uint32_t>(c.message_index_offsets.size() * 10));
  for (const auto& [id, offset] : c.message_index_offsets) {
    w.u16(id);
    w.u64(offset);
  }
  w.u64(c.message_index_length);
  w.string(c.compression);
  w.u64(c.compressed_size);
  w.u64(c.uncompressed_size);
  w.end_record(at);
}

void write_statistics(ByteWriter& w, const Statistics& s) {
  const auto at = w.begin_record(Opcode::statistics);
  w.u64(s.message_count);
  w.u16(s.schema_count);
  w.u32(s.channel_count);
  w.u32(s.attachment_count);
  w.u32(s.metadata_count);
  w.u32(s.chunk_count);
  w.u64(s.message_start_time_ns);
  w.u64(s.message_end_time_ns);
  w.u32(static_cast<std::uint32_t>(s.channel_message_counts.size() * 10));
  for (const auto& [id, n] : s.channel_message_counts) {
    w.u16(id);
    w.u64(n);
  }
  w.end_record(at);
}

void write_summary_offset(ByteWriter& w, const SummaryOffset& s) {
  const auto at = w.begin_record(Opcode::summary_offset);
  w.u8(s.group_opcode);
  w.u64(s.group_start);
  w.u64(s.group_length);
  w.end_record(at);
}

void write_data_end(ByteWriter& w, std::uint32_t data_section_crc) {
  const auto at = w.begin_record(Opcode::data_end);
  w.u32(data_section_crc);
  w.end_record(at);
}

Header parse_header(std::span<const std::byte> content) {
  ByteReader r(content);
  Header h;
  h.profile = r.string("Header.profile");
  h.library = r.string("Header.library");
  return h;
}

Footer parse_footer(std::span<const std::byte> content) {
  ByteReader r(content);
  Footer f;
  f.summary_start = r.u64("Footer.summary_start");
  f.summary_offset_start = r.u64("Footer.summary_offset_start");
  f.summary_crc = r.u32("Footer.summary_crc");
  return f;
}

Schema parse_schema(std::span<const std::byte> content) {
  ByteReader r(content);
  Schema s;
  s.id = r.u16("Schema.id");
  s.name = r.string("Schema.name");
  s.encoding = r.string("Schema.encoding");
  s.data = r.bytes32("Schema.data");
  return s;
}

Channel parse_channel(std::span<const std::byte> content) {
  ByteReader r(content);
  Channel c;
  c.id = r.u16("Channel.id");
  c.schema_id = r.u16("Channel.schema_id");
  c.topic = r.string("Channel.topic");
  c.message_encoding = r.string("Channel.message_encoding");
  c.metadata = r.string_map("Channel.metadata");
  return c;
}

MessageHeader parse_message_header(std::span<const std::byte> content) {
  ByteReader r(content);
  MessageHeader m;
  m.channel_id = r.u16("Message.channel_id");
  m.sequence = r.u32("Message.sequence");
  m.log_time = r.u64("Message.log_time");
  m.publish_time = r.u64("Message.publish_time");
  return m;
}

ChunkHeader parse_chunk_header(std::span<const std::byte> prefix, std::uint64_t content_length) {
  ByteReader r(prefix);
  ChunkHeader c;
  c.message_start_time = r.u64("Chunk.message_start_time");
  c.message_end_time = r.u64("Chunk.message_end_time");
  c.uncompressed_size = r.u64("Chunk.uncompressed_size");
  c.uncompressed_crc = r.u32("Chunk.uncompressed_crc");
  c.compression = r.string("Chunk.compression");
  c.compressed_size = r.u64("Chunk.records length");
  c.records_at = r.pos();
  if (c.compressed_size > content_length - c.records_at) {
    throw FormatError(c.records_at - 8, "Chunk.records declares " + std::to_string(c.compressed_size) + " bytes, only " +
                                            std::to_string(content_length - c.records_at) + " remain in the record");
  }
  return c;
}

MessageIndex parse_message_index(std::span<const std::byte> content) {
  ByteReader r(content);
  MessageIndex m;
  m.channel_id = r.u16("MessageIndex.channel_id");
  const std::uint64_t base = r.pos() + 4;
  ByteReader entries(r.sized32("MessageIndex.records"));
  if (entries.remaining() % 16 != 0) {
    throw FormatError(base - 4, "MessageIndex.records is " + std::to_string(entries.remaining()) +
                                    " bytes, not a whole number of (uint64, uint64) entries");
  }
  m.entries.reserve(entries.remaining() / 16);
  while (entries.remaining() > 0) {
    const std::uint64_t t = entries.u64("MessageIndex.records");
    m.entries.emplace_back(t, entries.u64("MessageIndex.records"));
  }
  return m;
}

namespace {

std::map<std::uint16_t, std::uint64_t> parse_u16_u64_map(ByteReader& r, const char* field) {
  const std::uint64_t base = r.pos();
  ByteReader entries(r.sized32(field));
  if (entries.remaining() % 10 != 0) {
    throw FormatError(
        base, std::string(field) + " is " + std::to_string(entries.remaining()) + " bytes, not a whole number of (uint16, uint64) entries");
  }
  std::map<std::uint16_t, std::uint64_t> m;
  while (entries.remaining() > 0) {
    const std::uint16_t k = entries.u16(field);
    m[k] = entries.u64(field);
  }
  return m;
}

}  // namespace

ChunkIndex parse_chunk_index(std::span<const std::byte> content) {
  ByteReader r(content);
  ChunkIndex c;
  c.message_start_time = r.u64("ChunkIndex.message_start_time");
  c.message_end_time = r.u64("ChunkIndex.message_end_time");
  c.chunk_start_offset = r.u64("ChunkIndex.chunk_start_offset");
  c.chunk_length = r.u64("ChunkIndex.chunk_length");
  c.message_index_offsets = parse_u16_u64_map(r, "ChunkIndex.message_index_offsets");
  c.message_index_length = r.u64("ChunkIndex.message_index_length");
  c.compression = r.string("ChunkIndex.compression");
  c.compressed_size = r.u64("ChunkIndex.compressed_size");
  c.uncompressed_size = r.u64("ChunkIndex.uncompressed_size");
  return c;
}

Statistics parse_statistics(std::span<const std::byte> content) {
  ByteReader r(content);
  Statistics s;
  s.message_count = r.u64("Statistics.message_count");
  s.schema_count = r.u16("Statistics.schema_count");
  s.channel_count = r.u32("Statistics.channel_count");
  s.attachment_count = r.u32("Statistics.attachment_count");
  s.metadata_count = r.u32("Statistics.metadata_count");
  s.chunk_count = r.u32("Statistics.chunk_count");
  s.message_start_time_ns = r.u64("Statistics.message_start_time");
  s.message_end_time_ns = r.u64("Statistics.message_end_time");
  s.channel_message_counts = parse_u16_u64_map(r, "Statistics.channel_message_counts");
  return s;
}

SummaryOffset parse_summary_offset(std::span<const std::byte> content) {
  ByteReader r(content);
  SummaryOffset s;
  s.group_opcode = r.u8("SummaryOffset.group_opcode");
  s.group_start = r.u64("SummaryOffset.group_start");
  s.group_length = r.u64("SummaryOffset.group_length");
  return s;
}

std::uint32_t parse_data_end(std::span<const std::byte> content) {
  ByteReader r(content);
  return r.u32("DataEnd.data_section_crc");
}

}  // namespace tecs::recording::detail
