#include "tecs/recording/mcap_writer.hpp"

#include <algorithm>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "byte_io.hpp"
#include "compression.hpp"
#include "file_io.hpp"
#include "records.hpp"
#include "tecs/recording/crc32.hpp"
#include "tecs/recording/format.hpp"

namespace tecs::recording {

using detail::ByteWriter;

struct McapWriter::Impl {
  std::mutex mutex;  //!< every public call holds it: calls from several threads are serialized
  std::filesystem::path path;
  WriterOptions options;
  detail::OutputFile file;
  detail::Compressor compressor;
  bool open = true;
  std::optional<std::string> failed;  //!< a write failed: what the system said

  std::uint64_t file_pos = 0;  //!< [byte] written so far
  Crc32 data_crc;              //!< over every byte of the data section written so far

  std::vector<Schema> schemas;    //!< id = index + 1
  std::vector<Channel> channels;  //!< id = index + 1
  Statistics stats;
  std::vector<detail::ChunkIndex> chunk_indexes;
  WriterStats writer_stats;

  // The chunk being filled: its uncompressed records and, per channel, (log_time, offset).
  std::vector<std::byte> chunk_records;
  std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_entries;  //!< by channel id - 1
  std::uint64_t chunk_start_time = 0;
  std::uint64_t chunk_end_time = 0;
  std::uint64_t chunk_messages = 0;

  std::vector<std::byte> compressed;  //!< reused buffers
  std::vector<std::byte> out;

  Impl(const std::filesystem::path& p, WriterOptions o)
      : path(p), options(std::move(o)), file(p), compressor(options.compression, options.compression_level) {
    if (options.library.empty()) options.library = std::string("tecs ") + TECS_VERSION_STRING;
    if (options.chunk_size_bytes == 0) options.chunk_size_bytes = 1;
    out = Bytes(kMagic.begin(), kMagic.end());
    ByteWriter w(out);
    detail::write_header(w, Header{options.profile, options.library});
    emit_data(out);
  }

  //! Hands bytes of the data section to the file, counting them in the data CRC.
  void emit_data(std::span<const std::byte> bytes) {
    emit(bytes);
    if (options.compute_crcs) data_crc.update(bytes);
  }
  //! All of `bytes` or a RecordingError; after an error (a full disk) the file holds whole
  //! records up to file_pos and garbage beyond, until close() cuts it there.
  void emit(std::span<const std::byte> bytes) {
    if (failed) throw RecordingError(path.string() + ": an earlier write failed (" + *failed + ")");
    try {
      file.write(bytes);
    } catch (const RecordingError& e) {
      failed = e.what();
      throw;
    }
    file_pos += bytes.size();
    writer_stats.file_bytes = file_pos;
  }

  //! After a failed write: cut the file at its last whole record, end it with Data End, a
  //! footer without summary and the magic (a valid MCAP file, read chunk by chunk), close it.
  //! The chunk being filled is lost with the space it would need. Throws RecordingError when
  //! even that cannot be written (the file then ends at a whole record: readable, no footer).
  void close_after_failure() {
    file.truncate(file_pos);
    out.clear();
    ByteWriter w(out);
    detail::write_data_end(w, 0);  // 0: no CRC (the failed bytes were never counted, but be plain)
    detail::write_footer(w, detail::Footer{0, 0, 0});
    w.raw(kMagic);
    failed.reset();
    emit(out);
    file.close();
  }

  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
                     std::span<const std::byte> data) {
    if (channel_id == 0 || channel_id > channels.size()) {
      throw std::invalid_argument(path.string() + ": write on channel " + std::to_string(channel_id) + ", which was not added");
    }
    const std::uint64_t offset = chunk_records.size();
    ByteWriter w(chunk_records);
    detail::write_message(w, detail::MessageHeader{channel_id, sequence, log_time, publish_time}, data);
    chunk_index_entries[channel_id - 1u].emplace_back(log_time, offset);
    if (chunk_messages == 0) {
      chunk_start_time = chunk_end_time = log_time;
    } else {
      chunk_start_time = std::min(chunk_start_time, log_time);
      chunk_end_time = std::max(chunk_end_time, log_time);
    }
    ++chunk_messages;

    if (stats.message_count == 0) {
      stats.message_start_time_ns = stats.message_end_time_ns = log_time;
    } else {
      stats.message_start_time_ns = std::min(stats.message_start_time_ns, log_time);
      stats.message_end_time_ns = std::max(stats.message_end_time_ns, log_time);
    }
    ++stats.message_count;
    ++stats.channel_message_counts[channel_id];
    ++writer_stats.messages;
    if (chunk_records.size() >= options.chunk_size_bytes) flush_chunk();
  }

  //! Writes the chunk being filled, then its Message Index records, in one write.
  void flush_chunk() {
    if (chunk_records.empty()) return;
    const std::uint32_t crc = options.compute_crcs ? crc32(chunk_records) : 0;
    compressor.compress(chunk_records, compressed);

    detail::ChunkIndex index;
    index.message_start_time = chunk_messages ? chunk_start_time : 0;
    index.message_end_time = chunk_messages ? chunk_end_time : 0;
    index.chunk_start_offset = file_pos;
    index.compression = std::string(compression_name(options.compression));
    index.compressed_size = compressed.size();
    index.uncompressed_size = chunk_records.size();

    out.clear();
    ByteWriter w(out);
    const std::size_t at = w.begin_record(Opcode::chunk);
    w.u64(index.message_start_time);
    w.u64(index.message_end_time);
    w.u64(index.uncompressed_size);
    w.u32(crc);
    w.string(index.compression);
    w.u64(compressed.size());
    w.raw(compressed);
    w.end_record(at);
    index.chunk_length = out.size();

    for (std::size_t i = 0; i < chunk_index_entries.size(); ++i) {
      auto& entries = chunk_index_entries[i];
      if (entries.empty()) continue;
      const auto id = static_cast<std::uint16_t>(i + 1);
      index.message_index_offsets[id] = file_pos + out.size();
      detail::write_message_index(w, id, entries);
      entries.clear();
    }
    index.message_index_length = file_pos + out.size() - index.chunk_start_offset - index.chunk_length;
    emit_data(out);
    if (options.sync_chunks) file.sync();

    writer_stats.chunks += 1;
    writer_stats.uncompressed_bytes += index.uncompressed_size;
    writer_stats.compressed_bytes += index.compressed_size;
    chunk_indexes.push_back(std::move(index));
    ++stats.chunk_count;
    chunk_records.clear();
    chunk_messages = 0;
  }

  //! Appends a group of summary records of one opcode, noting its Summary Offset.
  template <class Fn>
  void summary_group(ByteWriter& w, Opcode op, std::uint64_t summary_start, std::vector<detail::SummaryOffset>& offsets,
                     Fn&& write_records) {
    const std::size_t before = w.size();
    write_records();
    if (w.size() > before) {
      offsets.push_back({static_cast<std::uint8_t>(op), summary_start + before, w.size() - before});
    }
  }

  //! Ends the file; after a failed write (now or earlier), ends it as close_after_failure()
  //! does and throws RecordingError saying what was kept.
  void close() {
    if (!open) return;
    open = false;
    if (!failed) {
      try {
        write_end();
        return;
      } catch (const RecordingError&) {
        if (!failed) throw;  // not a write (a compressor): nothing to salvage
      }
    }
    const std::string why = *failed;
    close_after_failure();
    throw RecordingError(why + "; the file is cut at its last whole chunk (" + std::to_string(file_pos) +
                         " bytes, no summary) and ends valid");
  }

  //! The last chunk, Data End, the summary, the footer and the magic.
  void write_end() {
    flush_chunk();

    out.clear();
    ByteWriter w(out);
    detail::write_data_end(w, options.compute_crcs ? data_crc.value() : 0);
    emit(out);

    const std::uint64_t summary_start = file_pos;
    stats.schema_count = static_cast<std::uint16_t>(schemas.size());
    stats.channel_count = static_cast<std::uint32_t>(channels.size());
    out.clear();
    std::vector<detail::SummaryOffset> offsets;
    summary_group(w, Opcode::schema, summary_start, offsets, [&] {
      for (const auto& s : schemas) detail::write_schema(w, s);
    });
    summary_group(w, Opcode::channel, summary_start, offsets, [&] {
      for (const auto& c : channels) detail::write_channel(w, c);
    });
    summary_group(w, Opcode::statistics, summary_start, offsets, [&] { detail::write_statistics(w, stats); });
    summary_group(w, Opcode::chunk_index, summary_start, offsets, [&] {
      for (const auto& c : chunk_indexes) detail::write_chunk_index(w, c);
    });
    const std::uint64_t summary_offset_start = summary_start + w.size();
    for (const auto& o : offsets) detail::write_summary_offset(w, o);

    // The footer's summary CRC covers the summary, the summary offsets and the footer up to
    // and including summary_offset_start.
    detail::write_footer(w, detail::Footer{summary_start, summary_offset_start, 0});
    const std::size_t crc_at = w.size() - 4;
    if (options.compute_crcs) {
      w.patch_u32(crc_at, crc32(std::span<const std::byte>(out).first(crc_at)));
    }
    w.raw(kMagic);
    emit(out);
    file.close();
  }
};

McapWriter::McapWriter(const std::filesystem::path& path, WriterOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {}

McapWriter::~McapWriter() {
  if (impl_ && impl_->open) {
    try {
      const std::lock_guard lock(impl_->mutex);
      impl_->close();
    } catch (...) {
      // A destructor cannot report; close() does.
    }
  }
}

McapWriter::McapWriter(McapWriter&&) noexcept = default;
McapWriter& McapWriter::operator=(McapWriter&&) noexcept = default;

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding, std::span<const std::byte> data) {
  Impl& m = *impl_;
  const std::lock_guard lock(m.mutex);
  if (!m.open) throw std::logic_error(m.path.string() + ": add_schema after close");
  for (const auto& s : m.schemas) {
    if (s.name == name && s.encoding == encoding && std::ranges::equal(s.data, data)) return s.id;
  }
  if (m.schemas.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument(m.path.string() + ": too many schemas (MCAP ids are 16-bit)");
  }
  Schema s{static_cast<std::uint16_t>(m.schemas.size() + 1), std::string(name), std::string(encoding), Bytes(data.begin(), data.end())};
  m.out.clear();
  ByteWriter w(m.out);
  detail::write_schema(w, s);
  m.emit_data(m.out);
  m.schemas.push_back(std::move(s));
  return m.schemas.back().id;
}

std::uint16_t McapWriter::add_channel(std::string_view topic, std::string_view message_encoding, std::uint16_t schema_id,
                                      const std::map<std::string, std::string>& metadata) {
  Impl& m = *impl_;
  const std::lock_guard lock(m.mutex);
  if (!m.open) throw std::logic_error(m.path.string() + ": add_channel after close");
  if (schema_id > m.schemas.size()) {
    throw std::invalid_argument(m.path.string() + ": channel \"" + std::string(topic) + "\" names schema " + std::to_string(schema_id) +
                                ", which was not added");
  }
  for (const auto& c : m.channels) {
    if (c.topic == topic && c.message_encoding == message_encoding && c.schema_id == schema_id && c.metadata == metadata) {
      return c.id;
    }
  }
  if (m.channels.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument(m.path.string() + ": too many channels (MCAP ids are 16-bit)");
  }
  Channel c{static_cast<std::uint16_t>(m.channels.size() + 1), schema_id, std::string(topic), std::string(message_encoding), metadata};
  m.out.clear();
  ByteWriter w(m.out);
  detail::write_channel(w, c);
  m.emit_data(m.out);
  m.channels.push_back(std::move(c));
  m.chunk_index_entries.emplace_back();
  return m.channels.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                       std::span<const std::byte> data) {
  const std::lock_guard lock(impl_->mutex);
  if (!impl_->open) throw std::logic_error(impl_->path.string() + ": write after close");
  impl_->write_message(channel_id, sequence, log_time_ns, publish_time_ns, data);
}

void McapWriter::flush() {
  const std::lock_guard lock(impl_->mutex);
  if (impl_->open) impl_->flush_chunk();
}

void McapWriter::close() {
  const std::lock_guard lock(impl_->mutex);
  impl_->close();
}

bool McapWriter::is_open() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->open;
}

const std::filesystem::path& McapWriter::path() const { return impl_->path; }

WriterStats McapWriter::stats() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->writer_stats;
}

}  // namespace tecs::recording
