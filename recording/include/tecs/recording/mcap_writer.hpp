#pragma once
// Writes an MCAP file (docs/recording.md): magic and Header; Schema and Channel records in the
// data section as they are added; messages grouped in Chunks of a target uncompressed size,
// optionally compressed (zstd, lz4 frame), each Chunk followed by its Message Index records;
// on close the Data End record, the Summary section (Schema, Channel, Statistics, Chunk Index),
// the Summary Offset records, the Footer and the closing magic.
//
// Each chunk is handed to the operating system (one write) as soon as it is complete, and so
// are the header, schemas and channels: a recorder killed mid-run leaves a file whose complete
// chunks McapReader reads (by scanning, since the summary is missing). Power loss is another
// matter: set WriterOptions::sync_chunks for an fdatasync after every chunk.
//
// Thread-safe: calls from several threads (say, one DDS listener per topic) are serialized
// on an internal mutex; messages are stored in the order the calls take it.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>

#include "tecs/recording/types.hpp"

namespace tecs::recording {

struct WriterOptions {
  std::string profile;                              //!< Header profile; "" = no well-known profile
  std::string library;                              //!< Header library; "" = "tecs <version>"
  Compression compression = Compression::zstd;      //!< of every chunk
  int compression_level = 0;                        //!< 0: the algorithm's default (zstd 3, lz4 fast)
  std::uint64_t chunk_size_bytes = 1024 * 1024ULL;  //!< [byte] a chunk closes once its uncompressed records reach this
  bool compute_crcs = true;                         //!< chunk, data section and summary CRCs (0 = "not available" when off)
  bool sync_chunks = false;                         //!< fdatasync after each chunk (survives power loss, costs time)
};

//! What the writer has done so far.
struct WriterStats {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;              //!< chunks on disk
  std::uint64_t uncompressed_bytes = 0;  //!< [byte] of chunk records before compression, chunks on disk
  std::uint64_t compressed_bytes = 0;    //!< [byte] of chunk records after compression, chunks on disk
  std::uint64_t file_bytes = 0;          //!< [byte] handed to the operating system
};

class McapWriter {
 public:
  //! Creates (truncates) `path` and writes the magic and the Header. Throws RecordingError.
  explicit McapWriter(const std::filesystem::path& path, WriterOptions options = {});
  //! Closes the file if close() was not called; errors are swallowed there, so call close().
  ~McapWriter();
  McapWriter(McapWriter&&) noexcept;
  McapWriter& operator=(McapWriter&&) noexcept;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  //! Adds a schema and returns its id (1, 2, ...); the same name, encoding and data added again
  //! return the id they have. Written to the file at once.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::span<const std::byte> data);
  //! Adds a channel and returns its id (1, 2, ...); `schema_id` must be 0 or an added schema.
  //! The same channel added again returns the id it has. Written to the file at once.
  std::uint16_t add_channel(std::string_view topic, std::string_view message_encoding, std::uint16_t schema_id,
                            const std::map<std::string, std::string>& metadata = {});

  //! Appends one message to the current chunk (which closes and goes to disk once it reaches
  //! the target size). `channel_id` must be an added channel. Throws std::invalid_argument for
  //! an unknown channel, RecordingError on I/O failure.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::byte> data);
  void write(const Message& m) { write(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data); }

  //! Closes the current chunk now (if it holds anything) and hands it to the operating system.
  void flush();
  //! Writes the last chunk, Data End, the summary, the footer and the magic, and closes the
  //! file. Further calls do nothing. Throws RecordingError.
  void close();
  bool is_open() const;

  const std::filesystem::path& path() const;
  WriterStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tecs::recording
