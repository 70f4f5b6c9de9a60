// Files laid out as other MCAP writers do, built byte by byte from the specification: Schema
// and Channel records inside the chunks (the usual layout of chunked writers), and an
// unchunked file with Message records straight in the data section. The reader must read
// both, by scanning, in file and log-time order, with topic filters.
#include <gtest/gtest.h>

#include "recording_fixtures.hpp"
#include "tecs/recording/crc32.hpp"
#include "tecs/recording/mcap_reader.hpp"

namespace tecs::recording::test {
namespace {

struct Builder {
  Buffer b;
  void u8(unsigned v) { b.push_back(static_cast<std::byte>(v)); }
  void u16(std::uint64_t v) { le(v, 2); }
  void u32(std::uint64_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void str(const std::string& s) {
    u32(s.size());
    for (char c : s) u8(static_cast<unsigned char>(c));
  }
  void raw(std::span<const std::byte> x) { b.insert(b.end(), x.begin(), x.end()); }
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) u8(static_cast<unsigned>((v >> (8 * i)) & 0xFF));
  }
  void record(unsigned op, const Builder& content) {
    u8(op);
    u64(content.b.size());
    raw(content.b);
  }
};

Builder schema(std::uint16_t id, const std::string& name) {
  Builder c;
  c.u16(id);
  c.str(name);
  c.str("omgidl");
  c.str("module m { struct " + name.substr(3) + " { long x; }; };");  // bytes: same layout as a string
  return c;
}

Builder channel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic) {
  Builder c;
  c.u16(id);
  c.u16(schema_id);
  c.str(topic);
  c.str("cdr");
  c.u32(0);  // empty metadata map
  return c;
}

Builder message(std::uint16_t channel_id, std::uint32_t seq, std::uint64_t t, unsigned fill) {
  Builder c;
  c.u16(channel_id);
  c.u32(seq);
  c.u64(t);
  c.u64(t);
  for (int i = 0; i < 20; ++i) c.u8(fill);
  return c;
}

//! Footer without summary, and the closing magic.
void finish(Builder& f) {
  Builder de;
  de.u32(0);
  f.record(0x0F, de);
  Builder footer;
  footer.u64(0);
  footer.u64(0);
  footer.u32(0);
  f.record(0x02, footer);
  f.raw(kMagicBytes);
}

Builder start() {
  Builder f;
  f.raw(kMagicBytes);
  Builder h;
  h.str("");
  h.str("another writer 1.0");
  f.record(0x01, h);
  return f;
}

TEST(Foreign, SchemasAndChannelsInsideChunks) {
  Builder f = start();
  // Chunk 1 defines schema 1 and channel 1; chunk 2 defines channel 2 and overlaps in time.
  for (int k = 0; k < 2; ++k) {
    Builder recs;
    if (k == 0) {
      recs.record(0x03, schema(1, "m::A"));
      recs.record(0x04, channel(1, 1, "/a"));
    } else {
      recs.record(0x04, channel(2, 1, "/b"));
    }
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint64_t t = 100ULL * i + 50 * static_cast<std::uint64_t>(k);
      recs.record(0x05, message(static_cast<std::uint16_t>(k + 1), i, t, static_cast<unsigned>(10 * k + i)));
    }
    Builder chunk;
    chunk.u64(50 * static_cast<std::uint64_t>(k));        // start time
    chunk.u64(200 + 50 * static_cast<std::uint64_t>(k));  // end time
    chunk.u64(recs.b.size());
    chunk.u32(crc32(recs.b));
    chunk.str("");
    chunk.u64(recs.b.size());
    chunk.raw(recs.b);
    f.record(0x06, chunk);
  }
  finish(f);
  const auto path = test_dir() / "foreign.mcap";
  write_file(path, f.b);

  McapReader r(path);
  EXPECT_TRUE(r.issues().empty()) << r.issues().front().to_string();
  EXPECT_FALSE(r.used_summary());
  EXPECT_EQ(r.header().library, "another writer 1.0");
  EXPECT_EQ(r.chunks().size(), 2u);
  const ReadResult all = r.read_messages();
  ASSERT_FALSE(all.error.has_value()) << all.error->to_string();
  std::vector<std::uint64_t> times;
  for (const auto& m : all.messages) times.push_back(m.log_time_ns);
  EXPECT_EQ(times, (std::vector<std::uint64_t>{0, 50, 100, 150, 200, 250}));
  EXPECT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.schemas().at(1).name, "m::A");
  MessageFilter only_b;
  only_b.topics = {"/b"};
  const ReadResult b = r.read_messages(only_b);
  ASSERT_EQ(b.messages.size(), 3u);
  EXPECT_EQ(b.messages[0].data[0], std::byte{10});
  EXPECT_FALSE(r.verify().has_value()) << r.verify()->to_string();
}

TEST(Foreign, UnchunkedMessages) {
  Builder f = start();
  f.record(0x03, schema(1, "m::A"));
  f.record(0x04, channel(3, 1, "/a"));
  f.record(0x05, message(3, 0, 30, 1));
  f.record(0x05, message(3, 1, 10, 2));
  f.record(0x05, message(3, 2, 20, 3));
  finish(f);
  const auto path = test_dir() / "unchunked.mcap";
  write_file(path, f.b);

  McapReader r(path);
  EXPECT_TRUE(r.issues().empty());
  EXPECT_TRUE(r.chunks().empty());
  const ReadResult by_time = r.read_messages();
  ASSERT_EQ(by_time.messages.size(), 3u);
  EXPECT_EQ(by_time.messages[0].sequence, 1u);
  EXPECT_EQ(by_time.messages[2].sequence, 0u);
  MessageFilter f2;
  f2.order = MessageOrder::file;
  f2.start_time_ns = 15;
  const ReadResult late = r.read_messages(f2);
  ASSERT_EQ(late.messages.size(), 2u);
  EXPECT_EQ(late.messages[0].log_time_ns, 30u);
  EXPECT_FALSE(r.verify().has_value()) << r.verify()->to_string();
}

}  // namespace
}  // namespace tecs::recording::test
