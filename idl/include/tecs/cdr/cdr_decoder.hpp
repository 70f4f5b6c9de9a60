#pragma once
// Decodes one serialized sample — the bytes DDS carried: a 4-byte encapsulation header, then
// the CDR body — by the type an IdlSchema describes, into a flat list of named values:
//
//   stamp.tick = 42, stamp.time_ns = 4200000000, segment = 0, tension_N = 10.5, ...
//   position_m[0], position_m[1], position_m[2]           fixed arrays, one value per element
//   reel_rate_m_per_s[0] ... [n-1]                         sequences, one value per element
//
// Encodings (the header's first two bytes, OMG XTypes 1.3, 7.6.3.1.2):
//   00 00 CDR big-endian, 00 01 CDR little-endian (XCDR1, what Cyclone writes for @final
//   structs); 00 06 / 00 07 PLAIN_CDR2 big/little-endian (XCDR2, @final structs).
// XCDR1 (OMG CDR, CORBA 3.x 15.3, with XTypes 1.3, 7.4.1.1): every primitive is aligned to its
// own size (1, 2, 4, 8) counted from the start of the body, i.e. the byte after the 4-byte
// header; a struct adds no padding of its own (its members align themselves); a string is a
// uint32 length counting the terminating NUL, then the bytes and the NUL; a sequence is a
// uint32 element count then the elements; a fixed array is its elements; an enum a uint32;
// a boolean one byte 0 or 1. XCDR2 differs in that 8-byte primitives align to 4, and in
// delimiter headers before appendable/mutable structs and collections of non-primitive
// elements, which this decoder refuses (not used by TECS).
// Up to 3 bytes may follow the last member (padding to a multiple of 4; the encapsulation
// options' two low bits count them); anything more is an error: the schema does not describe
// the data.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tecs/cdr/idl_schema.hpp"

namespace tecs::cdr {

//! A sample that does not decode: what() names the byte offset (from the start of the sample,
//! header included), the field path and its type, and what was expected.
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! One decoded value.
struct Value {
  enum class Kind : std::uint8_t { boolean, signed_integer, unsigned_integer, real, text };
  Kind kind = Kind::real;
  bool b = false;
  std::int64_t i = 0;
  std::uint64_t u = 0;
  double d = 0.0;
  std::string s;
  //! The value as a double (integers converted, booleans 0/1); text gives NaN.
  double as_double() const;
  //! For CSV and messages: integers in decimal, doubles with 17 significant digits (they read
  //! back to the same bits), booleans 0/1, text as is.
  std::string to_string() const;
};

struct Field {
  std::string path;  //!< "stamp.tick", "position_m[2]", "reel_rate_m_per_s[0]"
  Value value;
};

//! The encapsulation of a sample.
struct Encapsulation {
  bool little_endian = true;
  int xcdr_version = 1;        //!< 1 or 2
  unsigned padding_bytes = 0;  //!< options & 3
};
//! Reads the 4-byte header; throws DecodeError for a short sample or an encoding it cannot decode.
Encapsulation read_encapsulation(std::span<const std::byte> sample);

//! The tick and sim time of any TECS sample: the leading TickStamp's two int64 (body bytes 0-16,
//! i.e. sample bytes 4-20, in the header's byte order). Throws DecodeError for a short sample.
struct StampValue {
  std::int64_t tick = 0;
  std::int64_t time_ns = 0;
};
StampValue read_stamp(std::span<const std::byte> sample);

class CdrDecoder {
 public:
  //! A decoder for the struct `type_name` of `schema` (which it copies). Throws SchemaError for
  //! an unknown type, or one this decoder cannot decode (mutable structs).
  CdrDecoder(IdlSchema schema, std::string_view type_name);
  CdrDecoder(const CdrDecoder&) = delete;  // root_ points into schema_
  CdrDecoder& operator=(const CdrDecoder&) = delete;
  CdrDecoder(CdrDecoder&&) = default;  // std::map nodes move with the map
  CdrDecoder& operator=(CdrDecoder&&) = default;

  //! Decodes `sample` (header included), replacing `out`'s content; reuses its storage.
  //! Throws DecodeError.
  void decode(std::span<const std::byte> sample, std::vector<Field>& out) const;
  std::vector<Field> decode(std::span<const std::byte> sample) const;

  //! Paths of the @key members (in member order), "" prefix for the top-level struct.
  const std::vector<std::string>& key_paths() const { return key_paths_; }
  const StructDef& root() const { return *root_; }
  const IdlSchema& schema() const { return schema_; }

 private:
  IdlSchema schema_;
  const StructDef* root_;
  std::vector<std::string> key_paths_;
};

}  // namespace tecs::cdr
