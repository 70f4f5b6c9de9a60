#pragma once
// McapReader's state, shared by the reader (mcap_reader.cpp) and the verifier (mcap_verify.cpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "file_io.hpp"
#include "records.hpp"
#include "tecs/recording/mcap_reader.hpp"

namespace tecs::recording {

//! The largest uncompressed chunk we accept [byte]: a corrupted size must not make us
//! allocate without bound (our chunks are ~1 MiB, other writers' under 10 MiB).
inline constexpr std::uint64_t kMaxChunkBytes = 1ull << 30;

//! A record that holds messages: a Chunk, or a Message outside chunks.
struct DataBlock {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  //!< [byte] of the record
  std::uint64_t length = 0;  //!< [byte] of the whole record
  std::uint64_t start_time = 0;
  std::uint64_t end_time = 0;
  std::vector<std::uint16_t> channels;  //!< empty: unknown
};

//! A record's opcode and where it is: [offset, offset + 9 + content_length).
struct RecordSpan {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;
  std::uint64_t content_length = 0;
  std::uint64_t end() const { return offset + kRecordPrefixBytes + content_length; }
};

struct McapReader::Impl {
  std::filesystem::path path;
  detail::InputFile file;
  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::optional<Statistics> statistics;
  std::vector<ChunkInfo> chunks;
  std::vector<DataBlock> blocks;  //!< in file order
  std::vector<Issue> issues;
  bool used_summary = false;
  bool data_complete = false;
  std::optional<Issue> end_issue;  //!< where an incomplete data section ends
  std::uint64_t header_end = 0;    //!< [byte] after the Header record; 0 if there is none

  explicit Impl(const std::filesystem::path& p);

  Issue issue(std::uint64_t offset, std::string what) const { return Issue{path.string(), offset, std::move(what)}; }
  Issue& note(Issue i) {
    issues.push_back(std::move(i));
    return issues.back();
  }

  //! Reads the record prefix at `offset` and checks it against `limit` (the end of the region
  //! it must lie in). Returns the problem, if any.
  std::optional<Issue> frame(std::uint64_t offset, std::uint64_t limit, RecordSpan& out) const;
  std::optional<Issue> read_header();
  bool read_summary();
  //! What a summary holds that the reader keeps.
  struct SummaryRecords {
    std::vector<detail::ChunkIndex> indexes;
    std::map<std::uint16_t, Schema> schemas;
    std::map<std::uint16_t, Channel> channels;
    std::optional<Statistics> statistics;
  };
  std::optional<detail::Footer> read_footer();
  bool read_summary_bytes(const detail::Footer& footer, std::vector<std::byte>& s);
  bool parse_summary(const detail::Footer& footer, const std::vector<std::byte>& s, SummaryRecords& out);
  bool summary_record(const RecordSpan& r, std::span<const std::byte> content, const detail::Footer& footer, SummaryRecords& out);
  void scan_data();
  void add_schema(const Schema& s, std::uint64_t at);
  void add_channel(const Channel& c, std::uint64_t at);
};

//! "0x0a1b2c3d"
std::string hex32(std::uint32_t v);
//! "Chunk record (op 0x06)"
std::string record_name(std::uint8_t opcode);

}  // namespace tecs::recording
