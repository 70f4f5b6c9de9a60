// The bytes our writer puts on disk, checked against the MCAP specification by hand (the
// library's reader is not used): magic at both ends; Header; Schema and Channel records before
// the first Chunk; each Chunk followed by one Message Index per channel in it, whose entries
// point at Message records of the uncompressed chunk; Data End with the CRC of every byte
// before it; the Summary (Schema, Channel, Statistics, Chunk Index groups) with Summary
// Offsets pointing at each group; the Footer's offsets and its CRC. CRCs are recomputed bit
// by bit; zstd and lz4 chunks are decompressed with libzstd and liblz4 directly.
#include <gtest/gtest.h>
#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <map>
#include <set>

#include "recording_fixtures.hpp"
#include "tecs/recording/mcap_writer.hpp"

namespace tecs::recording::test {
namespace {

std::string str(std::span<const std::byte> c, std::size_t at) {
  const auto n = static_cast<std::size_t>(le(c, at, 4));
  return {reinterpret_cast<const char*>(c.data() + at + 4), n};
}

Buffer decompress_by_hand(const std::string& compression, std::span<const std::byte> in, std::size_t size) {
  Buffer out(size);
  if (compression.empty()) {
    out.assign(in.begin(), in.end());
  } else if (compression == "zstd") {
    EXPECT_EQ(ZSTD_decompress(out.data(), out.size(), in.data(), in.size()), size);
  } else if (compression == "lz4") {
    LZ4F_dctx* d = nullptr;
    LZ4F_createDecompressionContext(&d, LZ4F_VERSION);
    std::size_t out_n = out.size(), in_n = in.size();
    EXPECT_EQ(LZ4F_decompress(d, out.data(), &out_n, in.data(), &in_n, nullptr), 0u);  // 0: frame complete
    EXPECT_EQ(out_n, size);
    EXPECT_EQ(in_n, in.size());
    LZ4F_freeDecompressionContext(d);
  } else {
    ADD_FAILURE() << "compression " << compression;
  }
  return out;
}

class Structure : public ::testing::TestWithParam<Compression> {};

TEST_P(Structure, FileFollowsTheSpecification) {
  const auto path = test_dir() / "run.mcap";
  const Sample s = make_sample(3, 400);
  WriterOptions o;
  o.compression = GetParam();
  o.chunk_size_bytes = 32 * 1024ULL;
  write_sample(path, s, o);
  const Buffer file = read_file(path);
  const std::span<const std::byte> b(file);
  const std::size_t n = b.size();
  ASSERT_GT(n, 100u);

  // Magic at both ends.
  EXPECT_TRUE(std::equal(kMagicBytes.begin(), kMagicBytes.end(), b.begin()));
  EXPECT_TRUE(std::equal(kMagicBytes.begin(), kMagicBytes.end(), b.end() - 8));

  // Footer: op 0x02, 20 content bytes, just before the closing magic.
  const std::size_t footer = n - 8 - 29;
  ASSERT_EQ(static_cast<int>(b[footer]), 0x02);
  ASSERT_EQ(le(b, footer + 1, 8), 20u);
  const auto summary_start = static_cast<std::size_t>(le(b, footer + 9, 8));
  const auto summary_offset_start = static_cast<std::size_t>(le(b, footer + 17, 8));
  const auto summary_crc = static_cast<std::uint32_t>(le(b, footer + 25, 4));
  ASSERT_LT(summary_start, summary_offset_start);
  ASSERT_LT(summary_offset_start, footer);
  // Summary CRC: from the summary start through the footer's summary_offset_start field.
  EXPECT_EQ(summary_crc, bitwise_crc32(b.subspan(summary_start, footer + 25 - summary_start)));

  // Data section: Header first, then Schemas and Channels, then Chunks with their indexes.
  const auto data = walk(b, 8, summary_start);
  ASSERT_GE(data.size(), 4u);
  EXPECT_EQ(data[0].opcode, 0x01);
  EXPECT_EQ(str(data[0].content, 0), "");
  EXPECT_EQ(str(data[0].content, 4).rfind("tecs ", 0), 0u);
  EXPECT_EQ(data.back().opcode, 0x0F);
  EXPECT_EQ(data.back().end(), summary_start);
  // Data End: the CRC of every byte before it, the opening magic and Header included.
  EXPECT_EQ(le(data.back().content, 0, 4), bitwise_crc32(b.first(data.back().offset)));

  std::size_t schemas = 0, channels = 0, messages = 0;
  std::vector<RawRecord> chunks;
  std::map<std::size_t, std::vector<RawRecord>> indexes_of;  // chunk offset -> its message indexes
  std::map<std::size_t, Buffer> records_of;                  // chunk offset -> uncompressed records
  for (std::size_t i = 1; i + 1 < data.size(); ++i) {
    const RawRecord& r = data[i];
    if (r.opcode == 0x03) {
      EXPECT_TRUE(chunks.empty()) << "Schema after a chunk";
      ++schemas;
    } else if (r.opcode == 0x04) {
      EXPECT_TRUE(chunks.empty()) << "Channel after a chunk";
      ++channels;
    } else if (r.opcode == 0x06) {
      chunks.push_back(r);
      const auto c = r.content;
      const std::string compression = str(c, 28);
      EXPECT_EQ(compression, std::string(compression_name(GetParam())));
      const std::size_t at = 32 + compression.size();
      const auto stored = static_cast<std::size_t>(le(c, at, 8));
      EXPECT_EQ(at + 8 + stored, c.size());
      const Buffer recs = decompress_by_hand(compression, c.subspan(at + 8, stored), static_cast<std::size_t>(le(c, 16, 8)));
      EXPECT_EQ(le(c, 24, 4), bitwise_crc32(recs)) << "chunk CRC at " << r.offset;
      std::uint64_t lo = ~0ull, hi = 0;
      for (const RawRecord& m : walk(recs, 0, recs.size())) {
        EXPECT_EQ(m.opcode, 0x05);
        lo = std::min(lo, le(m.content, 6, 8));
        hi = std::max(hi, le(m.content, 6, 8));
        ++messages;
      }
      EXPECT_EQ(le(c, 0, 8), lo);
      EXPECT_EQ(le(c, 8, 8), hi);
      records_of[r.offset] = recs;
    } else if (r.opcode == 0x07) {
      ASSERT_FALSE(chunks.empty());
      indexes_of[chunks.back().offset].push_back(r);
      // Every entry (log_time, offset) points at a Message of this channel in the chunk.
      const Buffer& recs = records_of[chunks.back().offset];
      const auto channel = le(r.content, 0, 2);
      const auto bytes = static_cast<std::size_t>(le(r.content, 2, 4));
      EXPECT_EQ(6 + bytes, r.content.size());
      for (std::size_t e = 6; e < 6 + bytes; e += 16) {
        const auto off = static_cast<std::size_t>(le(r.content, e + 8, 8));
        ASSERT_LT(off + 9 + 22, recs.size() + 1);
        EXPECT_EQ(static_cast<int>(recs[off]), 0x05);
        EXPECT_EQ(le(recs, off + 9, 2), channel);
        EXPECT_EQ(le(recs, off + 9 + 6, 8), le(r.content, e, 8));
      }
    } else {
      ADD_FAILURE() << "unexpected op " << int(r.opcode) << " at " << r.offset;
    }
  }
  EXPECT_EQ(schemas, 2u);
  EXPECT_EQ(channels, 3u);
  EXPECT_EQ(messages, s.messages.size());
  EXPECT_GT(chunks.size(), 3u);
  for (const auto& c : chunks) EXPECT_EQ(indexes_of[c.offset].size(), 3u) << "one index per channel";

  // Summary: grouped by opcode; Summary Offsets point at each group exactly.
  const auto summary = walk(b, summary_start, summary_offset_start);
  std::map<int, std::pair<std::size_t, std::size_t>> groups;  // op -> (start, length)
  int last = -1;
  for (const RawRecord& r : summary) {
    if (r.opcode != last) {
      EXPECT_FALSE(groups.contains(r.opcode)) << "op " << int(r.opcode) << " not grouped";
      groups[r.opcode] = {r.offset, 0};
      last = r.opcode;
    }
    groups[r.opcode].second += 9 + r.length;
  }
  EXPECT_EQ((std::set<int>{0x03, 0x04, 0x08, 0x0B}), [&] {
    std::set<int> k;
    for (const auto& [op, g] : groups) k.insert(op);
    return k;
  }());
  const auto offsets = walk(b, summary_offset_start, footer);
  EXPECT_EQ(offsets.size(), groups.size());
  for (const RawRecord& r : offsets) {
    ASSERT_EQ(r.opcode, 0x0E);
    const int op = static_cast<int>(r.content[0]);
    ASSERT_TRUE(groups.contains(op));
    EXPECT_EQ(le(r.content, 1, 8), groups[op].first);
    EXPECT_EQ(le(r.content, 9, 8), groups[op].second);
  }

  // Chunk Index records: one per chunk, in order, pointing at the chunk and its indexes.
  std::size_t k = 0;
  for (const RawRecord& r : summary) {
    if (r.opcode == 0x0B) {  // Statistics
      const auto c = r.content;
      EXPECT_EQ(le(c, 0, 8), s.messages.size());
      EXPECT_EQ(le(c, 8, 2), 2u);
      EXPECT_EQ(le(c, 10, 4), 3u);
      EXPECT_EQ(le(c, 14, 4), 0u);
      EXPECT_EQ(le(c, 18, 4), 0u);
      EXPECT_EQ(le(c, 22, 4), chunks.size());
      EXPECT_EQ(le(c, 26, 8), s.messages.front().log_time_ns);
      EXPECT_EQ(le(c, 34, 8), s.messages.back().log_time_ns);
      EXPECT_EQ(le(c, 42, 4), 3u * 10u);
      for (std::size_t e = 46; e < c.size(); e += 10) EXPECT_EQ(le(c, e + 2, 8), 400u);
    }
    if (r.opcode != 0x08) continue;
    ASSERT_LT(k, chunks.size());
    const RawRecord& chunk = chunks[k++];
    const auto c = r.content;
    EXPECT_EQ(le(c, 0, 8), le(chunk.content, 0, 8));
    EXPECT_EQ(le(c, 8, 8), le(chunk.content, 8, 8));
    EXPECT_EQ(le(c, 16, 8), chunk.offset);
    EXPECT_EQ(le(c, 24, 8), 9 + chunk.length);
    const auto map_bytes = static_cast<std::size_t>(le(c, 32, 4));
    const auto& idx = indexes_of[chunk.offset];
    EXPECT_EQ(map_bytes, idx.size() * 10);
    for (std::size_t e = 36; e < 36 + map_bytes; e += 10) {
      const auto channel = le(c, e, 2);
      const auto off = static_cast<std::size_t>(le(c, e + 2, 8));
      const auto it = std::ranges::find_if(idx, [&](const RawRecord& x) { return x.offset == off; });
      ASSERT_NE(it, idx.end()) << "message index offset " << off;
      EXPECT_EQ(le(it->content, 0, 2), channel);
    }
    std::size_t at = 36 + map_bytes;
    EXPECT_EQ(le(c, at, 8), idx.back().end() - idx.front().offset);  // message_index_length
    EXPECT_EQ(idx.front().offset, chunk.end());
    at += 8;
    const std::string compression = str(c, at);
    EXPECT_EQ(compression, str(chunk.content, 28));
    at += 4 + compression.size();
    EXPECT_EQ(le(c, at, 8), le(chunk.content, 32 + compression.size(), 8));  // compressed size
    EXPECT_EQ(le(c, at + 8, 8), le(chunk.content, 16, 8));                   // uncompressed size
  }
  EXPECT_EQ(k, chunks.size());
}

INSTANTIATE_TEST_SUITE_P(Compressions, Structure, kAllCompressions, compression_param_name);

// Chunks go to disk as they close: after flush() the file holds magic, Header, Schema,
// Channel and a complete Chunk with its Message Index, before close().
TEST(StructureFlush, CompleteChunksAreOnDiskBeforeClose) {
  const auto path = test_dir() / "run.mcap";
  McapWriter w(path);
  const auto ch = w.add_channel("t", "cdr", w.add_schema("T", "omgidl", to_bytes("struct T { long x; };")));
  const Bytes payload(100, std::byte{7});
  w.write(ch, 0, 10, 10, payload);
  const auto before = read_file(path);
  const auto ops = walk(before, 8, before.size());
  ASSERT_EQ(ops.size(), 3u);  // Header, Schema, Channel; the message waits in its chunk
  w.flush();
  const auto after = read_file(path);
  const auto recs = walk(after, 8, after.size());
  ASSERT_EQ(recs.size(), 5u);
  EXPECT_EQ(recs[3].opcode, 0x06);
  EXPECT_EQ(recs[4].opcode, 0x07);
  EXPECT_EQ(w.stats().chunks, 1u);
  w.close();
}

}  // namespace
}  // namespace tecs::recording::test
