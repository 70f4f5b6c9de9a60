// McapReader::verify: a full pass over every byte, checking the file against the spec and the
// summary against the data it indexes.
#include <algorithm>

#include "compression.hpp"
#include "reader_impl.hpp"
#include "tecs/recording/crc32.hpp"
#include "tecs/recording/format.hpp"

namespace tecs::recording {

using detail::FormatError;

namespace {

//! What the data section holds, as found.
struct Found {
  std::vector<detail::ChunkIndex> chunks;  //!< as a Chunk Index would describe them
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  Statistics stats;
  std::uint64_t data_end = 0;      //!< [byte] of the Data End record
  std::uint64_t data_end_end = 0;  //!< [byte] after it
};

class Verifier {
 public:
  explicit Verifier(McapReader::Impl& r) : r_(r), size_(r.file.size()) {}

  std::optional<Issue> run() {
    if (r_.header_end == 0) return r_.issues.empty() ? r_.issue(0, "no Header record") : r_.issues.front();
    if (auto i = data_section()) return i;
    if (auto i = summary()) return i;
    return std::nullopt;
  }

 private:
  std::optional<Issue> data_section() {
    Crc32 crc;
    std::vector<std::byte> b;
    r_.file.read(0, r_.header_end, b);
    crc.update(b);
    std::uint64_t pos = r_.header_end;
    std::vector<std::byte> chunk_records;  // the last chunk's, for its message indexes
    while (true) {
      RecordSpan rec;
      if (auto i = r_.frame(pos, size_, rec)) return i;
      r_.file.read(pos, rec.end() - pos, b);
      const auto content = std::span<const std::byte>(b).subspan(kRecordPrefixBytes);
      const auto op = static_cast<Opcode>(rec.opcode);
      try {
        if (op == Opcode::data_end) {
          const std::uint32_t stored = detail::parse_data_end(content);
          if (stored != 0 && stored != crc.value()) {
            return r_.issue(pos, "data section CRC mismatch: Data End says " + hex32(stored) + ", bytes [0, " + std::to_string(pos) +
                                     ") give " + hex32(crc.value()));
          }
          found_.data_end = pos;
          found_.data_end_end = rec.end();
          return std::nullopt;
        }
        crc.update(b);
        switch (op) {
          case Opcode::schema: {
            Schema s = detail::parse_schema(content);
            if (s.id != 0) found_.schemas.emplace(s.id, std::move(s));
            break;
          }
          case Opcode::channel: {
            Channel c = detail::parse_channel(content);
            if (c.schema_id != 0 && !found_.schemas.contains(c.schema_id)) {
              return r_.issue(pos, "Channel " + std::to_string(c.id) + " names schema " + std::to_string(c.schema_id) +
                                       ", which no earlier Schema record defines");
            }
            found_.channels.emplace(c.id, std::move(c));
            break;
          }
          case Opcode::message: {
            const auto m = detail::parse_message_header(content);
            if (auto i = count_message(m, pos, "")) return i;
            break;
          }
          case Opcode::chunk:
            if (auto i = chunk(rec, content, chunk_records)) return i;
            break;
          case Opcode::message_index:
            if (auto i = message_index(rec, content, chunk_records)) return i;
            break;
          case Opcode::header:
          case Opcode::footer:
          case Opcode::chunk_index:
          case Opcode::attachment_index:
          case Opcode::statistics:
          case Opcode::metadata_index:
          case Opcode::summary_offset:
            return r_.issue(pos, record_name(rec.opcode) +
                                     " in the data section, where the spec does not allow it "
                                     "(expected the Data End record before the summary)");
          case Opcode::attachment:
            ++found_.stats.attachment_count;
            break;
          case Opcode::metadata:
            ++found_.stats.metadata_count;
            break;
          default:
            break;
        }
      } catch (const FormatError& e) {
        return r_.issue(pos + kRecordPrefixBytes + e.offset(), record_name(rec.opcode) + ": " + e.what());
      }
      last_op_ = rec.opcode;
      pos = rec.end();
    }
  }

  std::optional<Issue> count_message(const detail::MessageHeader& m, std::uint64_t at, const std::string& where) {
    if (!found_.channels.contains(m.channel_id)) {
      return r_.issue(at, where + "Message on channel " + std::to_string(m.channel_id) + ", which no earlier Channel record defines");
    }
    Statistics& s = found_.stats;
    if (s.message_count == 0) {
      s.message_start_time_ns = s.message_end_time_ns = m.log_time;
    } else {
      s.message_start_time_ns = std::min(s.message_start_time_ns, m.log_time);
      s.message_end_time_ns = std::max(s.message_end_time_ns, m.log_time);
    }
    ++s.message_count;
    ++s.channel_message_counts[m.channel_id];
    return std::nullopt;
  }

  std::optional<Issue> chunk(const RecordSpan& rec, std::span<const std::byte> content, std::vector<std::byte>& out) {
    const detail::ChunkHeader h = detail::parse_chunk_header(content, content.size());
    const std::string err =
        detail::decompress(h.compression, content.subspan(h.records_at, h.compressed_size), h.uncompressed_size, kMaxChunkBytes, out);
    if (!err.empty()) return r_.issue(rec.offset + kRecordPrefixBytes + h.records_at, "Chunk records: " + err);
    if (h.uncompressed_crc != 0 && crc32(out) != h.uncompressed_crc) {
      return r_.issue(rec.offset, "Chunk CRC mismatch: the record says " + hex32(h.uncompressed_crc) + ", its uncompressed records give " +
                                      hex32(crc32(out)));
    }
    detail::ChunkIndex ci;
    ci.chunk_start_offset = rec.offset;
    ci.chunk_length = rec.end() - rec.offset;
    ci.compression = h.compression;
    ci.compressed_size = h.compressed_size;
    ci.uncompressed_size = h.uncompressed_size;
    bool any = false;
    std::uint64_t lo = 0, hi = 0;
    std::uint64_t p = 0;
    const std::span<const std::byte> recs(out);
    auto where = [&](std::uint64_t at) {
      return "in the Chunk at byte " + std::to_string(rec.offset) + ", at uncompressed offset " + std::to_string(at) + ": ";
    };
    while (p < recs.size()) {
      if (recs.size() - p < kRecordPrefixBytes) return r_.issue(rec.offset, where(p) + "truncated record prefix");
      const auto op = static_cast<std::uint8_t>(recs[p]);
      const std::uint64_t len = detail::load_u64(recs.data() + p + 1);
      if (len > recs.size() - p - kRecordPrefixBytes) {
        return r_.issue(rec.offset,
                        where(p) + record_name(op) + " declares " + std::to_string(len) + " content bytes, more than the chunk holds");
      }
      const auto c = recs.subspan(p + kRecordPrefixBytes, len);
      try {
        switch (static_cast<Opcode>(op)) {
          case Opcode::message: {
            const auto m = detail::parse_message_header(c);
            if (auto i = count_message(m, rec.offset, where(p))) return i;
            lo = any ? std::min(lo, m.log_time) : m.log_time;
            hi = any ? std::max(hi, m.log_time) : m.log_time;
            any = true;
            break;
          }
          case Opcode::schema: {
            Schema s = detail::parse_schema(c);
            if (s.id != 0) found_.schemas.emplace(s.id, std::move(s));
            break;
          }
          case Opcode::channel: {
            Channel ch = detail::parse_channel(c);
            found_.channels.emplace(ch.id, std::move(ch));
            break;
          }
          default:
            return r_.issue(rec.offset, where(p) + record_name(op) +
                                            " inside a chunk (only Schema, Channel and "
                                            "Message records belong there)");
        }
      } catch (const FormatError& e) {
        return r_.issue(rec.offset, where(p + kRecordPrefixBytes + e.offset()) + record_name(op) + ": " + e.what());
      }
      p += kRecordPrefixBytes + len;
    }
    if (h.message_start_time != (any ? lo : 0) || h.message_end_time != (any ? hi : 0)) {
      return r_.issue(rec.offset, "Chunk says its messages span [" + std::to_string(h.message_start_time) + ", " +
                                      std::to_string(h.message_end_time) + "] ns, they span [" + std::to_string(lo) + ", " +
                                      std::to_string(hi) + "]");
    }
    ci.message_start_time = h.message_start_time;
    ci.message_end_time = h.message_end_time;
    found_.chunks.push_back(std::move(ci));
    ++found_.stats.chunk_count;
    return std::nullopt;
  }

  //! A Message Index must follow its chunk (or another index of it) and point at messages of
  //! its channel with its log times.
  std::optional<Issue> message_index(const RecordSpan& rec, std::span<const std::byte> content, const std::vector<std::byte>& recs) {
    if (found_.chunks.empty() ||
        (last_op_ != static_cast<std::uint8_t>(Opcode::chunk) && last_op_ != static_cast<std::uint8_t>(Opcode::message_index))) {
      return r_.issue(rec.offset, "Message Index not directly after a Chunk or another Message Index");
    }
    const detail::MessageIndex mi = detail::parse_message_index(content);
    for (const auto& [t, off] : mi.entries) {
      if (off > recs.size() || recs.size() - off < kRecordPrefixBytes + detail::kMessageHeaderBytes ||
          static_cast<std::uint8_t>(recs[off]) != static_cast<std::uint8_t>(Opcode::message)) {
        return r_.issue(rec.offset, "Message Index of channel " + std::to_string(mi.channel_id) + " points at offset " +
                                        std::to_string(off) + ", which is no Message record of the chunk before it");
      }
      const auto m = detail::parse_message_header(std::span<const std::byte>(recs).subspan(off + kRecordPrefixBytes));
      if (m.channel_id != mi.channel_id || m.log_time != t) {
        return r_.issue(rec.offset, "Message Index entry (" + std::to_string(t) + " ns, offset " + std::to_string(off) +
                                        ") does not match the message there (channel " + std::to_string(m.channel_id) + ", " +
                                        std::to_string(m.log_time) + " ns)");
      }
    }
    auto& ci = found_.chunks.back();
    ci.message_index_offsets[mi.channel_id] = rec.offset;
    ci.message_index_length += rec.end() - rec.offset;
    return std::nullopt;
  }

  // The summary's records, and how they are grouped by opcode: (opcode, start, length) of each run.
  struct SummaryRecords {
    std::vector<detail::SummaryOffset> groups;
    std::vector<detail::ChunkIndex> indexes;
    std::map<std::uint16_t, Schema> schemas;
    std::map<std::uint16_t, Channel> channels;
    std::optional<Statistics> stats;
  };

  // The trailer: the footer record and the closing magic, the footer's fields against the file.
  // `has_summary` false: the footer says there is none (and rightly).
  std::optional<Issue> footer(detail::Footer& f, bool& has_summary) {
    has_summary = false;
    if (size_ < found_.data_end_end + kTrailerBytes) {
      return r_.issue(found_.data_end_end,
                      "expected the footer and closing magic after the data section; the file ends at byte " + std::to_string(size_));
    }
    const std::uint64_t footer_at = size_ - kTrailerBytes;
    std::vector<std::byte> t;
    r_.file.read(footer_at, kTrailerBytes, t);
    const std::span<const std::byte> trailer(t);
    if (!std::ranges::equal(trailer.last(kMagic.size()), kMagic)) return r_.issue(size_ - kMagic.size(), "expected the closing MCAP magic");
    if (static_cast<std::uint8_t>(trailer[0]) != static_cast<std::uint8_t>(Opcode::footer) ||
        detail::load_u64(trailer.data() + 1) != kFooterContentBytes) {
      return r_.issue(footer_at, "expected the Footer record (op 0x02, 20 content bytes) before the closing magic");
    }
    f = detail::parse_footer(trailer.subspan(kRecordPrefixBytes));
    const std::uint64_t footer_fields = footer_at + kRecordPrefixBytes;
    if (f.summary_start == 0) {
      if (f.summary_offset_start != 0 || found_.data_end_end != footer_at) {
        return r_.issue(footer_fields, "Footer says there is no summary, but bytes [" + std::to_string(found_.data_end_end) + ", " +
                                           std::to_string(footer_at) + ") lie between Data End and the footer");
      }
      return std::nullopt;
    }
    if (f.summary_start != found_.data_end_end) {
      return r_.issue(footer_fields, "Footer.summary_start is " + std::to_string(f.summary_start) +
                                         ", the summary starts after Data End at byte " + std::to_string(found_.data_end_end));
    }
    const std::uint64_t summary_end = f.summary_offset_start != 0 ? f.summary_offset_start : footer_at;
    if (summary_end < f.summary_start || summary_end > footer_at) {
      return r_.issue(footer_fields + 8, "Footer.summary_offset_start " + std::to_string(f.summary_offset_start) + " lies outside [" +
                                             std::to_string(f.summary_start) + ", " + std::to_string(footer_at) + "]");
    }
    has_summary = true;
    return std::nullopt;
  }

  // One record of the summary, its opcode's group kept together as the spec asks.
  std::optional<Issue> summary_record(const RecordSpan& rec, std::uint64_t pos, std::span<const std::byte> content, SummaryRecords& out) {
    if (!out.groups.empty() && out.groups.back().group_opcode == rec.opcode) {
      out.groups.back().group_length += rec.end() - pos;
    } else {
      for (const auto& g : out.groups) {
        if (g.group_opcode == rec.opcode) {
          return r_.issue(pos, record_name(rec.opcode) +
                                   " in the summary apart from the others of its opcode "
                                   "(the spec asks for them grouped)");
        }
      }
      out.groups.push_back({rec.opcode, pos, rec.end() - pos});
    }
    switch (static_cast<Opcode>(rec.opcode)) {
      case Opcode::schema: {
        Schema sc = detail::parse_schema(content);
        out.schemas.emplace(sc.id, std::move(sc));
        break;
      }
      case Opcode::channel: {
        Channel c = detail::parse_channel(content);
        out.channels.emplace(c.id, std::move(c));
        break;
      }
      case Opcode::chunk_index:
        out.indexes.push_back(detail::parse_chunk_index(content));
        break;
      case Opcode::statistics:
        if (out.stats) return r_.issue(pos, "a second Statistics record in the summary");
        out.stats = detail::parse_statistics(content);
        break;
      case Opcode::attachment_index:
      case Opcode::metadata_index:
        break;
      default:
        return r_.issue(pos, record_name(rec.opcode) + " in the summary, where the spec does not allow it");
    }
    return std::nullopt;
  }

  std::optional<Issue> summary() {
    detail::Footer f;
    bool has_summary = false;
    if (auto i = footer(f, has_summary)) return i;
    if (!has_summary) return std::nullopt;
    const std::uint64_t footer_at = size_ - kTrailerBytes;
    const std::uint64_t summary_end = f.summary_offset_start != 0 ? f.summary_offset_start : footer_at;
    std::vector<std::byte> s;
    r_.file.read(f.summary_start, footer_at + kRecordPrefixBytes + 16 - f.summary_start, s);
    if (f.summary_crc != 0 && crc32(s) != f.summary_crc) {
      return r_.issue(f.summary_start,
                      "summary CRC mismatch: the footer says " + hex32(f.summary_crc) + ", the summary gives " + hex32(crc32(s)));
    }
    SummaryRecords found;
    for (std::uint64_t pos = f.summary_start; pos < summary_end;) {
      RecordSpan rec;
      if (auto i = r_.frame(pos, summary_end, rec)) return i;
      const auto content = std::span<const std::byte>(s).subspan(pos - f.summary_start + kRecordPrefixBytes, rec.content_length);
      try {
        if (auto i = summary_record(rec, pos, content, found)) return i;
      } catch (const FormatError& e) {
        return r_.issue(pos + kRecordPrefixBytes + e.offset(), record_name(rec.opcode) + ": " + e.what());
      }
      pos = rec.end();
    }
    if (auto i = summary_offsets(f, footer_at, found.groups)) return i;
    return cross_check(f.summary_start, found.schemas, found.channels, found.indexes, found.stats);
  }

  std::optional<Issue> summary_offsets(const detail::Footer& f, std::uint64_t footer_at, const std::vector<detail::SummaryOffset>& groups) {
    if (f.summary_offset_start == 0) return std::nullopt;
    std::vector<std::byte> b;
    for (std::uint64_t pos = f.summary_offset_start; pos < footer_at;) {
      RecordSpan rec;
      if (auto i = r_.frame(pos, footer_at, rec)) return i;
      if (rec.opcode != static_cast<std::uint8_t>(Opcode::summary_offset)) {
        return r_.issue(pos, "expected Summary Offset records (op 0x0e) before the footer, found " + record_name(rec.opcode));
      }
      r_.file.read(pos + kRecordPrefixBytes, rec.content_length, b);
      try {
        const detail::SummaryOffset so = detail::parse_summary_offset(b);
        const auto g = std::ranges::find_if(groups, [&](const auto& x) { return x.group_opcode == so.group_opcode; });
        if (g == groups.end() || g->group_start != so.group_start || g->group_length != so.group_length) {
          return r_.issue(pos, "Summary Offset for " + record_name(so.group_opcode) + " says [" + std::to_string(so.group_start) + ", +" +
                                   std::to_string(so.group_length) + "), which is not where the summary holds that group");
        }
      } catch (const FormatError& e) {
        return r_.issue(pos + kRecordPrefixBytes + e.offset(), std::string("Summary Offset: ") + e.what());
      }
      pos = rec.end();
    }
    return std::nullopt;
  }

  std::optional<Issue> cross_check(std::uint64_t at, const std::map<std::uint16_t, Schema>& schemas,
                                   const std::map<std::uint16_t, Channel>& channels, const std::vector<detail::ChunkIndex>& indexes,
                                   const std::optional<Statistics>& stats) {
    for (const auto& [id, s] : schemas) {
      const auto it = found_.schemas.find(id);
      if (it == found_.schemas.end() || !(it->second == s)) {
        return r_.issue(at, "summary Schema " + std::to_string(id) + " differs from the data section's");
      }
    }
    for (const auto& [id, c] : channels) {
      const auto it = found_.channels.find(id);
      if (it == found_.channels.end() || !(it->second == c)) {
        return r_.issue(at, "summary Channel " + std::to_string(id) + " differs from the data section's");
      }
    }
    if (!indexes.empty()) {
      if (indexes.size() != found_.chunks.size()) {
        return r_.issue(at, "the summary indexes " + std::to_string(indexes.size()) + " chunks, the data section holds " +
                                std::to_string(found_.chunks.size()));
      }
      for (std::size_t k = 0; k < indexes.size(); ++k) {
        const auto& a = indexes[k];
        const auto& b = found_.chunks[k];
        if (a.chunk_start_offset != b.chunk_start_offset || a.chunk_length != b.chunk_length ||
            a.message_start_time != b.message_start_time || a.message_end_time != b.message_end_time || a.compression != b.compression ||
            a.compressed_size != b.compressed_size || a.uncompressed_size != b.uncompressed_size ||
            (!a.message_index_offsets.empty() &&
             (a.message_index_offsets != b.message_index_offsets || a.message_index_length != b.message_index_length))) {
          return r_.issue(at, "Chunk Index " + std::to_string(k) + " does not describe the chunk at byte " +
                                  std::to_string(b.chunk_start_offset) + " as it is");
        }
      }
    }
    if (stats) {
      Statistics want = found_.stats;
      want.schema_count = static_cast<std::uint16_t>(found_.schemas.size());
      want.channel_count = static_cast<std::uint32_t>(found_.channels.size());
      if (stats->channel_message_counts.empty()) want.channel_message_counts.clear();
      if (!(*stats == want)) {
        return r_.issue(at, "Statistics (" + std::to_string(stats->message_count) + " messages, " + std::to_string(stats->chunk_count) +
                                " chunks) do not match the data section (" + std::to_string(want.message_count) + " messages, " +
                                std::to_string(want.chunk_count) + " chunks, or other counts or times)");
      }
    }
    return std::nullopt;
  }

  McapReader::Impl& r_;
  std::uint64_t size_;
  Found found_;
  std::uint8_t last_op_ = 0;
};

}  // namespace

std::optional<Issue> McapReader::verify() {
  Verifier v(*impl_);
  auto i = v.run();
  if (i) impl_->note(*i);
  return i;
}

}  // namespace tecs::recording
