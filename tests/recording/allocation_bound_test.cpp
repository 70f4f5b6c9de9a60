// The allocation bounds of the parsers of untrusted input (docs/quality.md, What bad input
// gets), measured by replacing operator new for this binary (allocation_watch.hpp) on inputs
// made to ask for more: lengths and counts far beyond the bytes that carry them.
//   CDR decoder: at most kCdrBytesPerSampleByte per byte of the sample, plus 64 KiB
//   IDL schema:  at most kIdlBytesPerTextByte per byte of the text, plus 64 KiB
//   MCAP reader: at most kMcapBytesPerFileByte per byte of the file (zstd's largest expansion), plus 1 MiB
//   scenario:    at most kScenarioBytesPerTextByte per byte of the text, plus 1 MiB
// Each bound is what the parser does on the worst inputs we could make (below), with room.
#include <gtest/gtest.h>
#include <zstd.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "allocation_watch.hpp"
#include "recording_fixtures.hpp"
#include "tecs/cdr/cdr_decoder.hpp"
#include "tecs/cdr/idl_schema.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/recording/mcap_reader.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {
namespace {

using allocation::AllocationWatch;
using recording::test::Buffer;

// A decoded field (its path and value) costs about 100 bytes, and a field takes at least one
// byte of the sample (a boolean); the vector of fields doubles as it grows.
constexpr std::size_t kCdrBytesPerSampleByte = 512;
// The parsed schema keeps each member (its name, type, array sizes) for a few bytes of text.
constexpr std::size_t kIdlBytesPerTextByte = 256;
// A 4-byte zstd block (3 bytes of header, 1 of run) makes 128 KiB: 32,768 times its size.
constexpr std::size_t kMcapBytesPerFileByte = ZSTD_BLOCKSIZE_MAX / 4 + 64;
// yaml-cpp's tree, the reader's key paths, the scenario made.
constexpr std::size_t kScenarioBytesPerTextByte = 512;
constexpr std::size_t kKiB = 1024;

std::string source_text(const std::string& relative) { return core::read_text_file(tecs::testing::source_dir().string() + "/" + relative); }

void put_u32(Buffer& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::byte>(v >> (8 * i));
}

// --- CDR -------------------------------------------------------------------------------------

// Every struct of tecs.idl, on 64-byte samples that are zero but for one 4-byte word of
// 0xFFFFFFF0 (a length or count of four billion wherever the decoder may read one), at every
// aligned offset: each decodes or is refused, within the bound.
TEST(AllocationBound, TheCdrDecoderOnLengthsOfFourBillion) {
  const cdr::IdlSchema schema = cdr::IdlSchema::parse(source_text("idl/tecs.idl"), "tecs.idl");
  std::size_t worst = 0, refused = 0, cases = 0;
  for (const auto& [name, def] : schema.structs()) {
    const cdr::CdrDecoder decoder(schema, name);
    for (std::size_t at = 4; at + 4 <= 64; at += 4) {
      Buffer sample(64, std::byte{0});
      sample[1] = std::byte{0x01};  // CDR little endian
      put_u32(sample, at, 0xFFFFFFF0u);
      const AllocationWatch watch;
      try {
        (void)decoder.decode(sample);
      } catch (const cdr::DecodeError& e) {
        ++refused;
        EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << name << " at " << at << ": " << e.what();
      }
      ++cases;
      worst = std::max(worst, watch.peak_bytes());
      ASSERT_LE(watch.peak_bytes(), kCdrBytesPerSampleByte * sample.size() + 64 * kKiB) << name << ", the word at byte " << at;
    }
  }
  std::cout << cases << " samples, " << refused << " refused, at most " << worst << " bytes live\n";
  EXPECT_GT(refused, 0u);
}

// A schema from a recording (MCAP files carry their own) with arrays of a billion elements and
// sequences of sequences: a short sample is refused before anything is made for the elements.
TEST(AllocationBound, TheCdrDecoderOnArraysOfABillion) {
  const std::string idl =
      "module m { struct Inner { double d[1000000000]; }; "
      "struct Huge { long a[1000000000]; sequence<sequence<double> > s; Inner inner[1000000000]; string t[1000000000]; }; };";
  const cdr::IdlSchema schema = cdr::IdlSchema::parse(idl, "huge.idl");
  const cdr::CdrDecoder decoder(schema, "m::Huge");
  Buffer sample(256, std::byte{0x7F});
  sample[0] = std::byte{0};
  sample[1] = std::byte{0x01};
  sample[2] = sample[3] = std::byte{0};
  const AllocationWatch watch;
  EXPECT_THROW((void)decoder.decode(sample), cdr::DecodeError);
  EXPECT_LE(watch.peak_bytes(), kCdrBytesPerSampleByte * sample.size() + 64 * kKiB);
}

// --- IDL -------------------------------------------------------------------------------------

TEST(AllocationBound, TheIdlParserOnDeepAndWideText) {
  std::string idl = "module a { ";
  for (int i = 0; i < 200; ++i) idl += "module m" + std::to_string(i) + " { ";
  idl += "struct S { ";
  for (int i = 0; i < 2000; ++i) idl += "sequence<sequence<double, 4000000000>, 4000000000> f" + std::to_string(i) + "[4000000][4000000]; ";
  idl += "}; ";
  for (int i = 0; i < 200; ++i) idl += "}; ";
  idl += "};";
  const AllocationWatch watch;
  try {
    (void)cdr::IdlSchema::parse(idl, "wide.idl");
  } catch (const cdr::SchemaError&) {
  }
  std::cout << idl.size() << " bytes of IDL, at most " << watch.peak_bytes() << " bytes live\n";
  EXPECT_LE(watch.peak_bytes(), kIdlBytesPerTextByte * idl.size() + 64 * kKiB);
}

// --- MCAP ------------------------------------------------------------------------------------

void put_u64(Buffer& b, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::byte>(v >> (8 * i)));
}
void put_u32(Buffer& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::byte>(v >> (8 * i)));
}
void put_string(Buffer& b, const std::string& s) {
  put_u32(b, static_cast<std::uint32_t>(s.size()));
  for (char c : s) b.push_back(static_cast<std::byte>(c));
}
void put_record(Buffer& b, std::uint8_t op, const Buffer& content) {
  b.push_back(static_cast<std::byte>(op));
  put_u64(b, content.size());
  b.insert(b.end(), content.begin(), content.end());
}

// The magic and a Header record: the start of every MCAP file.
Buffer mcap_start() {
  const std::string magic = "\x89MCAP0\r\n";
  Buffer b;
  for (char c : magic) b.push_back(static_cast<std::byte>(c));
  Buffer header;
  put_string(header, "");
  put_string(header, "hostile");
  put_record(b, 0x01, header);
  return b;
}

// A zstd frame of `n` zero bytes that does not say how long it is (no content size).
Buffer zstd_frame_without_size(std::size_t n) {
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_contentSizeFlag, 0);
  std::vector<char> in(n, 0), out(ZSTD_compressBound(n));
  const std::size_t size = ZSTD_compress2(cctx, out.data(), out.size(), in.data(), in.size());
  ZSTD_freeCCtx(cctx);
  Buffer b(size);
  std::memcpy(b.data(), out.data(), size);
  return b;
}

// Reads `bytes` as a file, every message in both orders, and verifies it, as tecs verify does;
// returns the reader's issues, each `FILE: byte OFFSET: WHAT` (none of these files reads clean).
std::string read_hostile(const Buffer& bytes, std::size_t& peak_bytes) {
  const auto path = recording::test::test_dir() / "hostile.mcap";
  recording::test::write_file(path, bytes);
  const AllocationWatch watch;
  std::string issues;
  {
    recording::McapReader reader(path);
    recording::MessageFilter by_file;
    by_file.order = recording::MessageOrder::file;
    reader.for_each_message(by_file, [](const recording::MessageView&) {});
    (void)reader.read_messages();
    (void)reader.verify();
    for (const auto& issue : reader.issues()) issues += issue.to_string() + "\n";
  }
  peak_bytes = watch.peak_bytes();
  return issues;
}

// A chunk that says it holds 512 MiB (under the reader's 1 GiB limit for a chunk) in a zstd
// frame of a few bytes that does not say its size: refused before the 512 MiB are allocated.
TEST(AllocationBound, TheMcapReaderOnAChunkThatClaimsMoreThanItsFrameCanHold) {
  const Buffer frame = zstd_frame_without_size(100);
  Buffer chunk;
  put_u64(chunk, 0);
  put_u64(chunk, 0);
  put_u64(chunk, 512ull << 20);  // uncompressed size
  put_u32(chunk, 0);             // no CRC
  put_string(chunk, "zstd");
  put_u64(chunk, frame.size());
  chunk.insert(chunk.end(), frame.begin(), frame.end());
  Buffer file = mcap_start();
  put_record(file, 0x06, chunk);
  std::size_t peak = 0;
  const std::string issues = read_hostile(file, peak);
  // Byte 85, where the chunk's records start: 8 (magic) + 24 (Header record) + 9 (the Chunk's
  // opcode and length) + 44 (its times, sizes, CRC, compression and records length).
  EXPECT_NE(issues.find("byte 85: Chunk records: zstd frame of " + std::to_string(frame.size()) + " bytes cannot hold the 536870912 bytes"),
            std::string::npos)
      << issues;
  std::cout << file.size() << "-byte file, at most " << peak << " bytes live\n";
  EXPECT_LE(peak, kMcapBytesPerFileByte * file.size() + 1024 * kKiB);
}

// Records whose lengths run past the end of the file, up to 2^63.
TEST(AllocationBound, TheMcapReaderOnRecordLengthsPastTheFile) {
  for (std::uint64_t length : {std::uint64_t{1} << 20, std::uint64_t{1} << 31, std::uint64_t{1} << 40, std::uint64_t{1} << 63}) {
    for (std::uint8_t op : std::initializer_list<std::uint8_t>{0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x0D}) {
      Buffer file = mcap_start();
      file.push_back(static_cast<std::byte>(op));
      put_u64(file, length);
      for (int i = 0; i < 64; ++i) file.push_back(std::byte{0x01});
      std::size_t peak = 0;
      const std::string issues = read_hostile(file, peak);
      // Byte 32: the record, after the magic (8) and the Header record (24).
      EXPECT_NE(issues.find("byte 32: "), std::string::npos) << issues << "op " << int{op} << ", length " << length;
      EXPECT_LE(peak, kMcapBytesPerFileByte * file.size() + 1024 * kKiB) << "op " << int{op} << ", length " << length;
    }
  }
}

// --- Scenario --------------------------------------------------------------------------------

// A shipped scenario, and one whose body list is a thousand aliases of one body (an anchor
// costs yaml-cpp nothing; a reader that copied what it points to would pay each time).
TEST(AllocationBound, TheScenarioLoaderOnAShippedFileAndOnAliases) {
  const std::string shipped = source_text("scenarios/crawl_1km_to_5km.yaml");
  {
    const AllocationWatch watch;
    (void)core::parse_scenario(shipped, "crawl_1km_to_5km.yaml");
    std::cout << shipped.size() << " bytes of scenario, at most " << watch.peak_bytes() << " bytes live\n";
    EXPECT_LE(watch.peak_bytes(), kScenarioBytesPerTextByte * shipped.size() + 1024 * kKiB);
  }
  std::string aliases = "name: aliases\nanchor: &b {name: x, mass_kg: 1000, radius_m: 1, beads: 200}\nbodies: [";
  for (int i = 0; i < 1000; ++i) aliases += "*b, ";
  aliases += "*b]\n";
  const AllocationWatch watch;
  EXPECT_THROW((void)core::parse_scenario(aliases, "aliases.yaml"), core::ScenarioError);
  std::cout << aliases.size() << " bytes of aliases, at most " << watch.peak_bytes() << " bytes live\n";
  EXPECT_LE(watch.peak_bytes(), kScenarioBytesPerTextByte * aliases.size() + 1024 * kKiB);
}

}  // namespace
}  // namespace tecs::testing
