// CRC-32 (IEEE 802.3, reflected 0xEDB88320) by slicing: eight tables let the loop take eight
// bytes a step; table[0] is the classic byte-at-a-time table, table[k][b] the CRC of byte b
// followed by k zero bytes.
#include "tecs/recording/crc32.hpp"

#include <array>

namespace tecs::recording {
namespace {

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables make_tables() {
  Tables t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t c = b;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    t[0][b] = c;
  }
  for (std::size_t k = 1; k < 8; ++k)
    for (std::size_t b = 0; b < 256; ++b) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
  return t;
}

constexpr Tables kTables = make_tables();

std::uint32_t byte_at(std::span<const std::byte> s, std::size_t i) { return static_cast<std::uint32_t>(s[i]); }

}  // namespace

void Crc32::update(std::span<const std::byte> bytes) {
  std::uint32_t c = state_;
  std::size_t i = 0;
  const std::size_t n = bytes.size();
  for (; i + 8 <= n; i += 8) {
    const std::uint32_t lo =
        c ^ (byte_at(bytes, i) | byte_at(bytes, i + 1) << 8 | byte_at(bytes, i + 2) << 16 | byte_at(bytes, i + 3) << 24);
    const std::uint32_t hi = byte_at(bytes, i + 4) | byte_at(bytes, i + 5) << 8 | byte_at(bytes, i + 6) << 16 | byte_at(bytes, i + 7) << 24;
    c = kTables[7][lo & 0xFFu] ^ kTables[6][(lo >> 8) & 0xFFu] ^ kTables[5][(lo >> 16) & 0xFFu] ^ kTables[4][lo >> 24] ^
        kTables[3][hi & 0xFFu] ^ kTables[2][(hi >> 8) & 0xFFu] ^ kTables[1][(hi >> 16) & 0xFFu] ^ kTables[0][hi >> 24];
  }
  for (; i < n; ++i) c = (c >> 8) ^ kTables[0][(c ^ byte_at(bytes, i)) & 0xFFu];
  state_ = c;
}

std::uint32_t crc32(std::span<const std::byte> bytes) {
  Crc32 c;
  c.update(bytes);
  return c.value();
}

}  // namespace tecs::recording
