#pragma once
// What an MCAP recording holds, independent of DDS: schemas (a type's IDL text), channels
// (a topic with its message encoding and schema) and messages (the serialized bytes, stamped
// with log and publish time). Times are integer nanoseconds (our sim time); the layout on disk
// is docs/recording.md.

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tecs::recording {

using Bytes = std::vector<std::byte>;

//! The bytes of a text (an IDL file, a metadata value) as a byte array.
Bytes to_bytes(std::string_view text);
//! The bytes as text (no check that they are UTF-8).
std::string to_string(std::span<const std::byte> bytes);

//! Chunk compression; the MCAP names are "", "zstd" and "lz4" (the LZ4 frame format).
enum class Compression { none, zstd, lz4 };
//! The name MCAP gives `c` in a Chunk record: "", "zstd" or "lz4".
std::string_view compression_name(Compression c);

//! The Header record (op 0x01).
struct Header {
  std::string profile;  //!< "" (no well-known profile) for our recordings
  std::string library;  //!< "tecs <version>" for our recordings
};

//! A Schema record (op 0x03). For DDS topics: encoding "omgidl", name the fully qualified
//! type name (`tecs::TetherTelemetry`), data the IDL text of the type and what it uses.
struct Schema {
  std::uint16_t id = 0;  //!< 1.. within a file (0 means "no schema")
  std::string name;
  std::string encoding;
  Bytes data;
  bool operator==(const Schema&) const = default;
};

//! A Channel record (op 0x04): one topic with its encoding. For DDS: message_encoding "cdr".
struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  //!< 0: no schema
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel&) const = default;
};

//! A Message record (op 0x05), owning its bytes.
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;         //!< per-channel counter of the publisher or recorder
  std::uint64_t log_time_ns = 0;      //!< [ns] when recorded (our sim time)
  std::uint64_t publish_time_ns = 0;  //!< [ns] when published (our sim time)
  Bytes data;                         //!< the serialized sample, e.g. CDR with its 4-byte encapsulation header
  bool operator==(const Message&) const = default;
};

//! A Statistics record (op 0x0B).
struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time_ns = 0;  //!< [ns] earliest log time; 0 without messages
  std::uint64_t message_end_time_ns = 0;    //!< [ns] latest log time; 0 without messages
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  bool operator==(const Statistics&) const = default;
};

//! A recording that cannot be written (I/O) or opened at all; what() names the file and the
//! system's reason. Problems in a recording's content are Issues, never exceptions.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Something wrong in a recording: where (byte offset from the start of the file) and what
//! was found against what was expected.
struct Issue {
  std::string file;          //!< the recording's path
  std::uint64_t offset = 0;  //!< [byte] from the start of the file
  std::string what;          //!< e.g. "Chunk record (op 0x06) declares 1048600 content bytes, but only 5123 remain in the file"
  //! `FILE: byte OFFSET: WHAT`
  std::string to_string() const;
};

}  // namespace tecs::recording
