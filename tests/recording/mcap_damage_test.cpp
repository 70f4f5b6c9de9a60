// Damaged recordings: the reader never crashes or throws on content, names the byte offset and
// what it expected, and still delivers everything before the damage.
//  - cut at every chunk boundary and in the middle of records: exactly the messages of the
//    complete chunks, in order, and an issue at the cut;
//  - a file without summary (valid by the spec) is read by scanning;
//  - a recorder killed mid-run (SIGKILL, no close) leaves its complete chunks readable;
//  - a corrupted chunk CRC is reported with the chunk's offset; a corrupted summary falls back
//    to scanning;
//  - fuzz: cut at every offset and flip a bit at every offset of a small valid file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "recording_fixtures.hpp"
#include "tecs/recording/mcap_reader.hpp"
#include "tecs/recording/mcap_writer.hpp"

namespace tecs::recording::test {
namespace {

struct Damaged {
  ReadResult result;
  std::vector<Issue> issues;
  bool data_complete;
  bool used_summary;
};

Damaged read_damaged(const std::filesystem::path& path) {
  McapReader r(path);
  MessageFilter f;
  f.order = MessageOrder::file;
  Damaged d{r.read_messages(f), {}, r.data_complete(), r.used_summary()};
  d.issues = r.issues();
  return d;
}

//! The first n messages of `want`, exactly.
void expect_prefix(const std::vector<Message>& got, const std::vector<Message>& want, std::size_t n, const std::string& where) {
  ASSERT_EQ(got.size(), n) << where;
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(got[i], want[i]) << where << ", message " << i;
}

class Damage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_dir();
    path_ = dir_ / "good.mcap";
    sample_ = make_sample(3, 120);
    WriterOptions o;
    o.compression = Compression::zstd;
    o.chunk_size_bytes = 8 * 1024ULL;
    write_sample(path_, sample_, o);
    good_ = read_file(path_);
    layout_ = data_layout(good_);
    ASSERT_GT(layout_.chunk_offsets.size(), 4u);
  }

  //! Messages in the chunks that end at or before `cut`.
  std::size_t messages_before(std::size_t cut) const {
    std::size_t n = 0;
    for (std::size_t k = 0; k < layout_.chunk_ends.size(); ++k) {
      if (layout_.chunk_ends[k] <= cut) n += layout_.chunk_messages[k];
    }
    return n;
  }

  //! Where the reader must say the data stops for a file cut at `cut`: the start of the record
  //! the cut falls in, or the cut itself at a record boundary.
  std::size_t record_start_at(std::size_t cut) const {
    const std::size_t header_end = layout_.records.front().offset;  // records start after the Header
    if (cut < header_end) return 8;
    for (const RawRecord& r : layout_.records) {
      if (r.offset <= cut && cut < r.end()) return r.offset;
    }
    return cut;
  }

  std::filesystem::path write_variant(const std::string& name, std::span<const std::byte> bytes) const {
    auto p = dir_ / name;
    write_file(p, bytes);
    return p;
  }

  std::filesystem::path dir_, path_;
  Sample sample_;
  Buffer good_;
  DataLayout layout_;
};

TEST_F(Damage, CutAtEveryChunkBoundaryAndMidRecord) {
  std::vector<std::size_t> cuts;
  for (std::size_t k = 0; k < layout_.chunk_offsets.size(); ++k) {
    const std::size_t start = layout_.chunk_offsets[k];
    const std::size_t end = layout_.chunk_ends[k];
    for (std::size_t c : {start, start + 1, start + 9, start + 40, (start + end) / 2, end - 1, end, end + 5}) cuts.push_back(c);
  }
  for (const RawRecord& r : layout_.records) cuts.push_back(r.offset + r.length / 2 + 4);  // inside every record
  for (std::size_t cut : cuts) {
    const auto p = write_variant("cut.mcap", std::span<const std::byte>(good_).first(cut));
    const Damaged d = read_damaged(p);
    const std::string where = "cut at " + std::to_string(cut);
    EXPECT_FALSE(d.used_summary) << where;
    EXPECT_FALSE(d.data_complete) << where;
    ASSERT_TRUE(d.result.error.has_value()) << where;
    EXPECT_EQ(d.result.error->offset, record_start_at(cut)) << where << ": " << d.result.error->to_string();
    EXPECT_NE(d.result.error->to_string().find("cut.mcap: byte "), std::string::npos);
    expect_prefix(d.result.messages, sample_.messages, messages_before(cut), where);
  }
}

TEST_F(Damage, CutMessageSaysWhatWasExpected) {
  const std::size_t chunk = layout_.chunk_offsets[2];
  const auto p = write_variant("cut.mcap", std::span<const std::byte>(good_).first(chunk + 100));
  const Damaged d = read_damaged(p);
  ASSERT_TRUE(d.result.error.has_value());
  EXPECT_EQ(d.result.error->offset, chunk);
  EXPECT_NE(d.result.error->what.find("Chunk record (op 0x06) declares"), std::string::npos) << d.result.error->what;
  EXPECT_NE(d.result.error->what.find("only 91 remain in the file"), std::string::npos) << d.result.error->what;
  // The missing footer is reported too, first.
  ASSERT_GE(d.issues.size(), 2u);
  EXPECT_NE(d.issues[0].what.find("Footer"), std::string::npos) << d.issues[0].what;
}

TEST_F(Damage, CutInTheSummaryStillReadsEverything) {
  for (std::size_t cut = layout_.data_end + 13; cut < good_.size(); cut += 7) {
    const Damaged d = read_damaged(write_variant("cut.mcap", std::span<const std::byte>(good_).first(cut)));
    EXPECT_FALSE(d.used_summary);
    EXPECT_TRUE(d.data_complete) << cut;
    EXPECT_FALSE(d.result.error.has_value()) << cut;
    EXPECT_FALSE(d.issues.empty()) << "the missing footer is an issue";
    expect_prefix(d.result.messages, sample_.messages, sample_.messages.size(), "cut at " + std::to_string(cut));
  }
}

// Valid by the spec: Data End, then a Footer with no summary (summary_start = 0).
TEST_F(Damage, FileWithoutSummaryIsScanned) {
  Buffer b(good_.begin(), good_.begin() + static_cast<std::ptrdiff_t>(layout_.data_end + 13));
  const Buffer footer = {std::byte{0x02},
                         std::byte{20},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {},
                         {}};
  b.insert(b.end(), footer.begin(), footer.end());
  b.insert(b.end(), kMagicBytes.begin(), kMagicBytes.end());
  McapReader r(write_variant("nosummary.mcap", b));
  EXPECT_TRUE(r.issues().empty()) << r.issues().front().to_string();
  EXPECT_FALSE(r.used_summary());
  EXPECT_TRUE(r.data_complete());
  EXPECT_FALSE(r.statistics().has_value());
  EXPECT_EQ(r.chunks().size(), layout_.chunk_offsets.size());
  EXPECT_EQ(r.channels().size(), 3u);
  const ReadResult got = r.read_messages();
  EXPECT_FALSE(got.error.has_value());
  expect_prefix(got.messages, sample_.messages, sample_.messages.size(), "no summary");
  MessageFilter f;
  f.topics = {"tecs/topic_2"};
  EXPECT_EQ(r.read_messages(f).messages.size(), 120u);
  EXPECT_FALSE(r.verify().has_value()) << r.verify()->to_string();
}

// A recorder killed mid-run: the child writes and is killed without closing.
TEST_F(Damage, KilledRecorderLeavesCompleteChunks) {
  const auto p = dir_ / "killed.mcap";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    WriterOptions o;
    o.chunk_size_bytes = 8 * 1024ULL;
    McapWriter w(p, o);
    for (const auto& s : sample_.schemas) w.add_schema(s.name, s.encoding, s.data);
    for (const auto& c : sample_.channels) w.add_channel(c.topic, c.message_encoding, c.schema_id, c.metadata);
    for (std::size_t i = 0; i < 250; ++i) w.write(sample_.messages[i]);
    ::raise(SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  McapReader r(p);
  EXPECT_FALSE(r.data_complete());
  const ReadResult got = r.read_messages();
  ASSERT_TRUE(got.error.has_value());
  EXPECT_EQ(got.error->offset, r.file_size());  // ends cleanly after the last complete chunk's indexes
  EXPECT_GT(got.messages.size(), 150u);         // all but the chunk being filled (< 8 kB = ~40 messages)
  expect_prefix(got.messages, sample_.messages, got.messages.size(), "killed");
}

TEST_F(Damage, CorruptedChunkCrcIsReportedWithTheChunkOffset) {
  // Uncompressed chunks, so that the flipped byte reaches the CRC check (zstd would refuse
  // the frame first).
  Sample s = make_sample(2, 200);
  WriterOptions o;
  o.compression = Compression::none;
  o.chunk_size_bytes = 4 * 1024ULL;
  write_sample(dir_ / "plain.mcap", s, o);
  Buffer b = read_file(dir_ / "plain.mcap");
  const DataLayout l = data_layout(b);
  ASSERT_GT(l.chunk_offsets.size(), 4u);
  const std::size_t bad = l.chunk_offsets[3];
  b[bad + 200] ^= std::byte{0x10};  // inside a message's data
  McapReader r(write_variant("badcrc.mcap", b));
  EXPECT_TRUE(r.used_summary());
  for (MessageOrder order : {MessageOrder::file, MessageOrder::log_time}) {
    MessageFilter f;
    f.order = order;
    const ReadResult got = r.read_messages(f);
    ASSERT_TRUE(got.error.has_value());
    EXPECT_EQ(got.error->offset, bad);
    EXPECT_NE(got.error->what.find("Chunk CRC mismatch"), std::string::npos) << got.error->what;
    expect_prefix(got.messages, s.messages, l.chunk_messages[0] + l.chunk_messages[1] + l.chunk_messages[2], "crc");
  }
  const auto v = r.verify();
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->offset, bad);
}

TEST_F(Damage, CorruptedSummaryFallsBackToScanning) {
  Buffer b = good_;
  b[layout_.data_end + 13 + 20] ^= std::byte{0x01};  // inside the first summary record
  McapReader r(write_variant("badsummary.mcap", b));
  EXPECT_FALSE(r.used_summary());
  ASSERT_FALSE(r.issues().empty());
  EXPECT_EQ(r.issues()[0].offset, layout_.data_end + 13);
  EXPECT_NE(r.issues()[0].what.find("summary CRC mismatch"), std::string::npos);
  const ReadResult got = r.read_messages();
  EXPECT_FALSE(got.error.has_value());
  EXPECT_EQ(got.messages.size(), sample_.messages.size());
}

TEST_F(Damage, NotAnMcapFile) {
  for (const std::string text : {"", "MCAP", "not an mcap file at all, just text that goes on for a while"}) {
    McapReader r(write_variant("text.mcap", to_bytes(text)));
    ASSERT_FALSE(r.issues().empty());
    EXPECT_EQ(r.issues()[0].offset, 0u);
    const ReadResult got = r.read_messages();
    EXPECT_TRUE(got.messages.empty());
    ASSERT_TRUE(got.error.has_value());
    EXPECT_TRUE(r.verify().has_value());
  }
}

// Fuzz-style: every cut and a bit flip at every offset of a small file (3 small chunks).
// Nothing throws or crashes; what is read is a prefix of what was written; every damage is
// found by verify() (every byte of a file of ours is covered by a magic, a CRC or a check).
class DamageFuzz : public ::testing::TestWithParam<Compression> {};

TEST_P(DamageFuzz, EveryCutAndEveryBitFlip) {
  const auto dir = test_dir();
  const Sample s = make_sample(2, 12);
  {
    const Compression c = GetParam();
    WriterOptions o;
    o.compression = c;
    o.chunk_size_bytes = 1500;
    write_sample(dir / "small.mcap", s, o);
    const Buffer good = read_file(dir / "small.mcap");
    const auto p = dir / "fuzz.mcap";
    const std::string name = compression_label(c);
    for (std::size_t i = 0; i < good.size(); ++i) {
      for (int variant = 0; variant < 2; ++variant) {
        Buffer b = good;
        if (variant == 0) {
          b.resize(i);
        } else {
          b[i] ^= static_cast<std::byte>(1u << (i % 8));
        }
        write_file(p, b);
        const std::string where = name + (variant == 0 ? " cut at " : " bit flip at ") + std::to_string(i);
        try {
          McapReader r(p);
          MessageFilter f;
          f.order = MessageOrder::file;
          const ReadResult got = r.read_messages(f);
          ASSERT_LE(got.messages.size(), s.messages.size()) << where;
          for (std::size_t k = 0; k < got.messages.size(); ++k) ASSERT_EQ(got.messages[k], s.messages[k]) << where;
          if (got.error) {
            EXPECT_LE(got.error->offset, good.size()) << where;
            EXPECT_FALSE(got.error->what.empty()) << where;
          }
          (void)r.read_messages();  // log-time order too
          const auto v = r.verify();
          ASSERT_TRUE(v.has_value()) << where << ": damage not found by verify()";
          EXPECT_LE(v->offset, good.size()) << where;
        } catch (const std::exception& e) {
          FAIL() << where << ": threw " << e.what();
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Compressions, DamageFuzz, kAllCompressions, compression_param_name);

}  // namespace
}  // namespace tecs::recording::test
