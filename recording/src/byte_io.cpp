#include "byte_io.hpp"

namespace tecs::recording::detail {

void ByteWriter::string(std::string_view s) {
  u32(static_cast<std::uint32_t>(s.size()));
  const auto* p = reinterpret_cast<const std::byte*>(s.data());
  out_.insert(out_.end(), p, p + s.size());
}

void ByteWriter::bytes32(std::span<const std::byte> b) {
  u32(static_cast<std::uint32_t>(b.size()));
  raw(b);
}

void ByteWriter::string_map(const std::map<std::string, std::string>& m) {
  const std::size_t at = size();
  u32(0);
  for (const auto& [k, v] : m) {
    string(k);
    string(v);
  }
  patch_u32(at, static_cast<std::uint32_t>(size() - at - 4));
}

std::size_t ByteWriter::begin_record(Opcode op) {
  const std::size_t at = size();
  u8(static_cast<std::uint8_t>(op));
  u64(0);
  return at;
}

void ByteWriter::end_record(std::size_t started_at) { patch_u64(started_at + 1, size() - started_at - kRecordPrefixBytes); }

void ByteWriter::patch_u32(std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) out_[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFFu);
}

void ByteWriter::patch_u64(std::size_t at, std::uint64_t v) {
  for (std::size_t i = 0; i < 8; ++i) out_[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFFu);
}

std::uint16_t load_u16(const std::byte* p) {
  return static_cast<std::uint16_t>(static_cast<unsigned>(p[0]) | static_cast<unsigned>(p[1]) << 8);
}

std::uint32_t load_u32(const std::byte* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<std::uint32_t>(p[i]);
  return v;
}

std::uint64_t load_u64(const std::byte* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<std::uint64_t>(p[i]);
  return v;
}

const std::byte* ByteReader::need(std::uint64_t n, const char* field) {
  if (n > remaining()) {
    throw FormatError(
        pos_, std::string(field) + " needs " + std::to_string(n) + " bytes, only " + std::to_string(remaining()) + " remain in the record");
  }
  const std::byte* p = in_.data() + pos_;
  pos_ += n;
  return p;
}

std::uint8_t ByteReader::u8(const char* field) { return static_cast<std::uint8_t>(*need(1, field)); }
std::uint16_t ByteReader::u16(const char* field) { return load_u16(need(2, field)); }
std::uint32_t ByteReader::u32(const char* field) { return load_u32(need(4, field)); }
std::uint64_t ByteReader::u64(const char* field) { return load_u64(need(8, field)); }

std::span<const std::byte> ByteReader::take(std::uint64_t n, const char* field) {
  const std::byte* p = need(n, field);
  return {p, static_cast<std::size_t>(n)};
}

std::string ByteReader::string(const char* field) {
  const std::uint32_t n = u32(field);
  const auto s = take(n, field);
  return {reinterpret_cast<const char*>(s.data()), s.size()};
}

std::vector<std::byte> ByteReader::bytes32(const char* field) {
  const std::uint32_t n = u32(field);
  const auto s = take(n, field);
  return {s.begin(), s.end()};
}

std::span<const std::byte> ByteReader::sized32(const char* field) {
  const std::uint32_t n = u32(field);
  return take(n, field);
}

std::map<std::string, std::string> ByteReader::string_map(const char* field) {
  const std::uint64_t base = pos_;
  ByteReader entries(sized32(field));
  std::map<std::string, std::string> m;
  try {
    while (entries.remaining() > 0) {
      std::string k = entries.string(field);
      m[std::move(k)] = entries.string(field);
    }
  } catch (const FormatError& e) {
    throw FormatError(base + 4 + e.offset(), e.what());
  }
  return m;
}

}  // namespace tecs::recording::detail
