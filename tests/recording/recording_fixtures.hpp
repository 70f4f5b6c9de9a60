#pragma once
// Test data for the recording tests: a deterministic sample of schemas, channels and messages
// shaped like the DDS topics (omgidl + cdr), files in a per-test temporary folder, and a
// by-hand MCAP walker that knows only the specification (not the library's reader), so that
// structure checks do not lean on the code they check.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tecs/recording/mcap_writer.hpp"
#include "tecs/recording/types.hpp"

namespace tecs::recording::test {

using Buffer = std::vector<std::byte>;

struct Sample {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<Message> messages;  //!< in write order
};

//! `topics` topics at 1 kHz for `ticks` ticks; payloads of 100-300 bytes shaped like CDR (an
//! encapsulation header, a tick counter, slowly varying doubles, some noise).
inline Sample make_sample(int topics, int ticks, std::uint64_t start_ns = 1'000'000'000) {
  Sample s;
  s.schemas.push_back({1, "tecs::TetherTelemetry", "omgidl",
                       to_bytes("module tecs { struct TetherTelemetry { unsigned long long tick; double tension_N[8]; }; };")});
  s.schemas.push_back(
      {2, "tecs::ReelCommand", "omgidl", to_bytes("module tecs { struct ReelCommand { unsigned long long tick; double rate_m_s; }; };")});
  for (int t = 0; t < topics; ++t) {
    s.channels.push_back({static_cast<std::uint16_t>(t + 1),
                          static_cast<std::uint16_t>(t % 2 + 1),
                          "tecs/topic_" + std::to_string(t),
                          "cdr",
                          {{"qos", "reliable"}, {"index", std::to_string(t)}}});
  }
  std::uint32_t noise = 12345;
  for (int k = 0; k < ticks; ++k) {
    for (int t = 0; t < topics; ++t) {
      Message m;
      m.channel_id = static_cast<std::uint16_t>(t + 1);
      m.sequence = static_cast<std::uint32_t>(k);
      m.log_time_ns = start_ns + static_cast<std::uint64_t>(k) * 1'000'000u;
      m.publish_time_ns = m.log_time_ns;
      const std::size_t n = 100 + static_cast<std::size_t>((t * 37 + k * 11) % 200);
      m.data.resize(n);
      m.data[0] = std::byte{0x00};
      m.data[1] = std::byte{0x01};  // CDR_LE encapsulation
      for (std::size_t i = 4; i < n; ++i) {
        noise = noise * 1664525u + 1013904223u;
        m.data[i] = static_cast<std::byte>(i % 8 < 5 ? (k >> (i % 4)) + t : static_cast<int>(noise >> 24));
      }
      s.messages.push_back(std::move(m));
    }
  }
  return s;
}

//! The folder of this test process's files: on tmpfs (/dev/shm) where there is one — the damage
//! tests rewrite small files thousands of times, which ext4 flushes to disk each time — else
//! in the temporary folder. Removed when the process ends.
inline const std::filesystem::path& scratch_root() {
  struct Root {
    std::filesystem::path path;
    Root() {
      std::error_code ec;
      const std::filesystem::path shm = "/dev/shm";
      const bool tmpfs = std::filesystem::is_directory(shm, ec) && ::access(shm.c_str(), W_OK) == 0;
      path = (tmpfs ? shm : std::filesystem::temp_directory_path()) / ("tecs_recording_" + std::to_string(::getpid()));
    }
    ~Root() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

//! A fresh folder for one test: <scratch root>/<suite>.<test>/
inline std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  auto dir = scratch_root() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

//! "none", "zstd", "lz4": for test names and messages.
inline std::string compression_label(Compression c) {
  return c == Compression::none ? std::string("none") : std::string(compression_name(c));
}
inline std::string compression_param_name(const ::testing::TestParamInfo<Compression>& p) { return compression_label(p.param); }
inline const auto kAllCompressions = ::testing::Values(Compression::none, Compression::zstd, Compression::lz4);

inline void write_sample(const std::filesystem::path& path, const Sample& s, WriterOptions options) {
  McapWriter w(path, std::move(options));
  for (const auto& sc : s.schemas) ASSERT_EQ(w.add_schema(sc.name, sc.encoding, sc.data), sc.id);
  for (const auto& c : s.channels) ASSERT_EQ(w.add_channel(c.topic, c.message_encoding, c.schema_id, c.metadata), c.id);
  for (const auto& m : s.messages) w.write(m);
  w.close();
}

inline Buffer read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> c((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Buffer b(c.size());
  if (!c.empty()) std::memcpy(b.data(), c.data(), c.size());
  return b;
}

inline void write_file(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// --- By hand, from the specification --------------------------------------------------------

inline std::uint64_t le(std::span<const std::byte> b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = v << 8 | static_cast<std::uint64_t>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

//! CRC-32/IEEE bit by bit, as the definition reads (independent of the library's tables).
inline std::uint32_t bitwise_crc32(std::span<const std::byte> b) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::byte x : b) {
    c ^= static_cast<std::uint32_t>(x);
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

inline const Buffer kMagicBytes = {std::byte{0x89}, std::byte{'M'}, std::byte{'C'},  std::byte{'A'},
                                   std::byte{'P'},  std::byte{'0'}, std::byte{'\r'}, std::byte{'\n'}};

struct RawRecord {
  std::uint8_t opcode;
  std::size_t offset;  //!< of the opcode
  std::size_t length;  //!< content bytes
  std::span<const std::byte> content;
  std::size_t end() const { return offset + 9 + length; }
};

//! The records of [from, to) of `b`; fails the test on bad framing.
inline std::vector<RawRecord> walk(std::span<const std::byte> b, std::size_t from, std::size_t to) {
  std::vector<RawRecord> out;
  std::size_t pos = from;
  while (pos < to) {
    EXPECT_LE(pos + 9, to) << "record prefix at " << pos;
    if (pos + 9 > to) break;
    const auto len = static_cast<std::size_t>(le(b, pos + 1, 8));
    EXPECT_LE(pos + 9 + len, to) << "record at " << pos;
    if (pos + 9 + len > to) break;
    out.push_back({static_cast<std::uint8_t>(b[pos]), pos, len, b.subspan(pos + 9, len)});
    pos += 9 + len;
  }
  return out;
}

//! The top-level records of a complete file from the Header to the Data End record, with the
//! number of messages each Chunk holds (from the Message Index records after it).
struct DataLayout {
  std::vector<RawRecord> records;  //!< after the Header
  std::vector<std::size_t> chunk_offsets;
  std::vector<std::size_t> chunk_ends;      //!< end of each Chunk record
  std::vector<std::size_t> chunk_messages;  //!< messages in each chunk
  std::size_t data_end = 0;                 //!< offset of the Data End record
};

inline DataLayout data_layout(std::span<const std::byte> b) {
  DataLayout d;
  const std::size_t header_end = 8 + 9 + static_cast<std::size_t>(le(b, 9, 8));
  for (const RawRecord& r : walk(b, header_end, b.size() - 37)) {
    d.records.push_back(r);
    if (r.opcode == 0x06) {
      d.chunk_offsets.push_back(r.offset);
      d.chunk_ends.push_back(r.end());
      d.chunk_messages.push_back(0);
    } else if (r.opcode == 0x07) {
      d.chunk_messages.back() += le(r.content, 2, 4) / 16;
    } else if (r.opcode == 0x0F) {
      d.data_end = r.offset;
      break;
    }
  }
  return d;
}

}  // namespace tecs::recording::test
