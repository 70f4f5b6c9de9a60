// Write -> read round trips through tecs::recording for each chunk compression: the schemas,
// channels, header and statistics come back as written, and every message's bytes, times,
// sequence and channel exactly; the topic and time filters, and both orders.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <thread>

#include "recording_fixtures.hpp"
#include "tecs/recording/mcap_reader.hpp"
#include "tecs/recording/mcap_writer.hpp"

namespace tecs::recording {
namespace {

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EverythingComesBackExactly) {
  const auto path = test::test_dir() / "run.mcap";
  const test::Sample s = test::make_sample(10, 300);  // 3000 messages, ~600 kB: several 64 kB chunks
  WriterOptions o;
  o.compression = GetParam();
  o.chunk_size_bytes = 64 * 1024ULL;
  test::write_sample(path, s, o);

  McapReader r(path);
  EXPECT_TRUE(r.issues().empty()) << r.issues().front().to_string();
  EXPECT_TRUE(r.used_summary());
  EXPECT_TRUE(r.data_complete());
  EXPECT_EQ(r.header().profile, "");
  EXPECT_EQ(r.header().library.rfind("tecs ", 0), 0u) << r.header().library;
  ASSERT_EQ(r.schemas().size(), s.schemas.size());
  for (const auto& sc : s.schemas) EXPECT_EQ(r.schemas().at(sc.id), sc);
  ASSERT_EQ(r.channels().size(), s.channels.size());
  for (const auto& c : s.channels) EXPECT_EQ(r.channels().at(c.id), c);

  ASSERT_TRUE(r.statistics().has_value());
  const Statistics& st = *r.statistics();
  EXPECT_EQ(st.message_count, s.messages.size());
  EXPECT_EQ(st.schema_count, 2u);
  EXPECT_EQ(st.channel_count, 10u);
  EXPECT_EQ(st.chunk_count, r.chunks().size());
  EXPECT_GT(r.chunks().size(), 5u);
  EXPECT_EQ(st.message_start_time_ns, s.messages.front().log_time_ns);
  EXPECT_EQ(st.message_end_time_ns, s.messages.back().log_time_ns);
  for (const auto& c : s.channels) EXPECT_EQ(st.channel_message_counts.at(c.id), 300u);
  for (const auto& ci : r.chunks()) {
    EXPECT_EQ(ci.compression, compression_name(GetParam()));
    if (GetParam() != Compression::none) {
      EXPECT_LT(ci.compressed_size, ci.uncompressed_size);
    }
  }

  for (MessageOrder order : {MessageOrder::log_time, MessageOrder::file}) {
    MessageFilter f;
    f.order = order;
    const ReadResult got = r.read_messages(f);
    EXPECT_FALSE(got.error.has_value()) << got.error->to_string();
    ASSERT_EQ(got.messages.size(), s.messages.size());
    for (std::size_t i = 0; i < s.messages.size(); ++i) ASSERT_EQ(got.messages[i], s.messages[i]) << "message " << i;
  }
  EXPECT_FALSE(r.verify().has_value()) << r.verify()->to_string();
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip, test::kAllCompressions, test::compression_param_name);

TEST(RoundTripFilter, TopicsAndTimeRange) {
  const auto path = test::test_dir() / "run.mcap";
  const test::Sample s = test::make_sample(4, 500);
  WriterOptions o;
  o.chunk_size_bytes = 16 * 1024ULL;
  test::write_sample(path, s, o);
  McapReader r(path);

  MessageFilter f;
  f.topics = {"tecs/topic_1", "tecs/topic_3"};
  f.start_time_ns = s.messages.front().log_time_ns + 100'000'000;  // tick 100 ...
  f.end_time_ns = f.start_time_ns + 50'000'000;                    // ... to tick 150, exclusive
  const ReadResult got = r.read_messages(f);
  ASSERT_FALSE(got.error.has_value());
  std::vector<Message> want;
  for (const auto& m : s.messages) {
    if ((m.channel_id == 2 || m.channel_id == 4) && m.log_time_ns >= f.start_time_ns && m.log_time_ns < *f.end_time_ns) {
      want.push_back(m);
    }
  }
  EXPECT_EQ(want.size(), 100u);
  EXPECT_EQ(got.messages, want);

  f.topics = {"no/such/topic"};
  EXPECT_TRUE(r.read_messages(f).messages.empty());
}

// Messages written out of time order (a late sample) come out in log-time order, equal times in
// file order; MessageOrder::file gives them as written.
TEST(RoundTripOrder, LogTimeMergesAcrossOverlappingChunks) {
  const auto path = test::test_dir() / "run.mcap";
  WriterOptions o;
  o.chunk_size_bytes = 200;  // a chunk every few messages
  McapWriter w(path, o);
  const auto ch = w.add_channel("a", "cdr", 0);
  const std::vector<std::uint64_t> times = {50, 10, 30, 30, 20, 70, 5, 60, 30, 40, 90, 80};
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Bytes data(40, static_cast<std::byte>(i));
    w.write(ch, static_cast<std::uint32_t>(i), times[i], times[i], data);
  }
  w.close();

  McapReader r(path);
  ASSERT_GT(r.chunks().size(), 2u);
  const ReadResult by_time = r.read_messages();
  ASSERT_EQ(by_time.messages.size(), times.size());
  for (std::size_t i = 1; i < times.size(); ++i) {
    const auto& a = by_time.messages[i - 1];
    const auto& b = by_time.messages[i];
    ASSERT_TRUE(a.log_time_ns < b.log_time_ns || (a.log_time_ns == b.log_time_ns && a.sequence < b.sequence)) << i;
  }
  MessageFilter f;
  f.order = MessageOrder::file;
  const ReadResult as_written = r.read_messages(f);
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(as_written.messages[i].sequence, i);
  EXPECT_FALSE(r.verify().has_value());
}

TEST(RoundTripWriter, DeduplicatesAndRefusesUnknownIds) {
  const auto path = test::test_dir() / "run.mcap";
  McapWriter w(path);
  const auto idl = to_bytes("struct A { long x; };");
  const auto s1 = w.add_schema("A", "omgidl", idl);
  EXPECT_EQ(w.add_schema("A", "omgidl", idl), s1);
  EXPECT_NE(w.add_schema("B", "omgidl", idl), s1);
  const auto c1 = w.add_channel("t", "cdr", s1);
  EXPECT_EQ(w.add_channel("t", "cdr", s1), c1);
  EXPECT_NE(w.add_channel("t", "cdr", s1, {{"k", "v"}}), c1);
  EXPECT_THROW(w.add_channel("u", "cdr", 9), std::invalid_argument);
  EXPECT_THROW(w.write(42, 0, 0, 0, idl), std::invalid_argument);
  w.close();
  EXPECT_THROW(w.write(c1, 0, 0, 0, idl), std::logic_error);
  EXPECT_THROW(McapWriter(test::test_dir() / "no" / "such" / "dir.mcap"), RecordingError);
  EXPECT_THROW(McapReader(test::test_dir() / "missing.mcap"), RecordingError);
}

// One thread per topic, as DDS listeners would call the recorder: every message arrives, each
// channel's in its own order, and the file is sound.
TEST(RoundTripWriter, ThreadsWriteConcurrently) {
  const auto path = test::test_dir() / "threads.mcap";
  constexpr int kThreads = 4;
  constexpr std::uint32_t kEach = 2000;
  {
    WriterOptions o;
    o.chunk_size_bytes = 16 * 1024ULL;
    McapWriter w(path, o);
    std::vector<std::thread> threads;
    threads.reserve(kThreads);
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&w, t] {
        const auto ch = w.add_channel("topic_" + std::to_string(t), "cdr", 0);
        for (std::uint32_t i = 0; i < kEach; ++i) {
          const Bytes data(64, static_cast<std::byte>(i));
          w.write(ch, i, 1000ULL * i, 1000ULL * i, data);
        }
      });
    }
    for (auto& th : threads) th.join();
    w.close();
  }
  McapReader r(path);
  MessageFilter f;
  f.order = MessageOrder::file;
  const ReadResult got = r.read_messages(f);
  ASSERT_FALSE(got.error.has_value());
  ASSERT_EQ(got.messages.size(), kThreads * kEach);
  std::map<std::uint16_t, std::uint32_t> next;
  for (const auto& m : got.messages) {
    ASSERT_EQ(m.sequence, next[m.channel_id]++) << "channel " << m.channel_id;
    ASSERT_EQ(m.data, Bytes(64, static_cast<std::byte>(m.sequence)));
  }
  EXPECT_FALSE(r.verify().has_value()) << r.verify()->to_string();
}

TEST(RoundTripWriter, EmptyRecordingIsValid) {
  const auto path = test::test_dir() / "empty.mcap";
  McapWriter(path).close();
  McapReader r(path);
  EXPECT_TRUE(r.issues().empty());
  EXPECT_TRUE(r.used_summary());
  EXPECT_TRUE(r.read_messages().messages.empty());
  EXPECT_FALSE(r.read_messages().error.has_value());
  EXPECT_FALSE(r.verify().has_value());
}

}  // namespace
}  // namespace tecs::recording
