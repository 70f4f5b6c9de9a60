#include "tecs/cdr/cdr_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace tecs::cdr {

double Value::as_double() const {
  switch (kind) {
    case Kind::boolean:
      return b ? 1.0 : 0.0;
    case Kind::signed_integer:
      return static_cast<double>(i);
    case Kind::unsigned_integer:
      return static_cast<double>(u);
    case Kind::real:
      return d;
    case Kind::text:
      return std::numeric_limits<double>::quiet_NaN();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string Value::to_string() const {
  switch (kind) {
    case Kind::boolean:
      return b ? "1" : "0";
    case Kind::signed_integer:
      return std::to_string(i);
    case Kind::unsigned_integer:
      return std::to_string(u);
    case Kind::real: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", d);
      return buf;
    }
    case Kind::text:
      return s;
  }
  return "";
}

namespace {

std::string hex2(std::byte a, std::byte b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02x %02x", static_cast<unsigned>(a), static_cast<unsigned>(b));
  return buf;
}

template <typename T>
T load(const std::byte* p, bool little) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if constexpr (sizeof(T) > 1) {
    if (little != (std::endian::native == std::endian::little)) {
      auto* b = reinterpret_cast<unsigned char*>(&v);
      for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(b[k], b[sizeof(T) - 1 - k]);
    }
  }
  return v;
}

// Reads the body of one sample; positions are relative to the body (the byte after the
// header), which is what CDR alignment counts from.
class Reader {
 public:
  Reader(const IdlSchema& schema, std::span<const std::byte> body, const Encapsulation& enc, std::vector<Field>& out)
      : schema_(schema), body_(body), enc_(enc), out_(out), max_align_(enc.xcdr_version == 2 ? 4 : 8) {}

  void structure(const StructDef& s) {
    if (s.extensibility == Extensibility::mutable_type) {
      fail("struct " + s.name + " is @mutable: parameter-list encodings are not supported");
    }
    if (s.extensibility == Extensibility::appendable && enc_.xcdr_version == 2) {
      fail("struct " + s.name + " is @appendable: XCDR2 delimited encoding is not supported");
    }
    for (const Member& m : s.members) {
      const std::size_t mark = path_.size();
      if (!path_.empty()) path_ += '.';
      path_ += m.name;
      member(m, 0);
      path_.resize(mark);
    }
  }

  std::size_t position() const { return pos_; }

 private:
  void member(const Member& m, std::size_t dim) {
    if (dim == m.array_dims.size()) {
      value(m.type);
      return;
    }
    if (enc_.xcdr_version == 2 && !is_primitive_like(m.type)) {
      fail("array of " + m.type.describe() + " in XCDR2 (delimited collections) is not supported");
    }
    for (std::uint32_t k = 0; k < m.array_dims[dim]; ++k) {
      const std::size_t mark = path_.size();
      path_ += '[' + std::to_string(k) + ']';
      member(m, dim + 1);
      path_.resize(mark);
    }
  }

  static bool is_primitive_like(const TypeSpec& t) { return t.kind == TypeKind::primitive || t.kind == TypeKind::enumeration; }

  void value(const TypeSpec& t) {
    switch (t.kind) {
      case TypeKind::primitive:
        primitive(t.primitive);
        return;
      case TypeKind::enumeration: {
        const std::uint32_t v = read<std::uint32_t>("enum " + t.name);
        const EnumDef* e = schema_.find_enum(t.name);
        if (e && v >= e->enumerators.size()) {
          fail_at(pos_ - 4, "enum " + t.name + " value " + std::to_string(v) + " is out of range (" +
                                std::to_string(e->enumerators.size()) + " enumerators)");
        }
        emit_signed(static_cast<std::int64_t>(v));
        return;
      }
      case TypeKind::string: {
        const std::size_t at = align(4);
        const std::uint32_t n = read<std::uint32_t>("string length");
        if (n == 0) fail_at(at, "string length 0 (CDR strings count their terminating NUL)");
        if (t.bound && n - 1 > t.bound)
          fail_at(at, "string of " + std::to_string(n - 1) + " characters exceeds its bound " + std::to_string(t.bound));
        need(n, "string of " + std::to_string(n) + " bytes");
        const char* p = reinterpret_cast<const char*>(body_.data() + pos_);
        if (p[n - 1] != '\0') fail_at(pos_ + n - 1, "string is not NUL-terminated");
        Value v;
        v.kind = Value::Kind::text;
        v.s.assign(p, n - 1);
        pos_ += n;
        out_.push_back({path_, std::move(v)});
        return;
      }
      case TypeKind::sequence: {
        const std::size_t at = align(4);
        const std::uint32_t n = read<std::uint32_t>("sequence length");
        if (t.bound && n > t.bound)
          fail_at(at, "sequence of " + std::to_string(n) + " elements exceeds its bound " + std::to_string(t.bound));
        if (enc_.xcdr_version == 2 && !is_primitive_like(*t.element)) {
          fail_at(at, "sequence of " + t.element->describe() + " in XCDR2 (delimited collections) is not supported");
        }
        // Every element takes at least one byte: a count beyond what remains is corrupt (and
        // must not make us loop or allocate for billions of elements).
        if (n > body_.size() - pos_ && n > 0) {
          fail_at(at,
                  "sequence length " + std::to_string(n) + " exceeds the " + std::to_string(body_.size() - pos_) + " bytes that remain");
        }
        for (std::uint32_t k = 0; k < n; ++k) {
          const std::size_t mark = path_.size();
          path_ += '[' + std::to_string(k) + ']';
          value(*t.element);
          path_.resize(mark);
        }
        return;
      }
      case TypeKind::structure: {
        const StructDef* s = schema_.find_struct(t.name);
        if (!s) fail("unknown struct " + t.name);
        structure(*s);
        return;
      }
    }
  }

  void primitive(Primitive p) {
    const std::string_view what = name_of(p);
    switch (p) {
      case Primitive::boolean: {
        const std::size_t at = pos_;
        const auto v = read<std::uint8_t>(what);
        if (v > 1) fail_at(at, "boolean byte is " + std::to_string(v) + ", expected 0 or 1");
        Value x;
        x.kind = Value::Kind::boolean;
        x.b = v == 1;
        out_.push_back({path_, x});
        return;
      }
      case Primitive::char8: {
        Value x;
        x.kind = Value::Kind::text;
        x.s.assign(1, static_cast<char>(read<std::uint8_t>(what)));
        out_.push_back({path_, std::move(x)});
        return;
      }
      case Primitive::octet:
      case Primitive::uint8:
        emit_unsigned(read<std::uint8_t>(what));
        return;
      case Primitive::int8:
        emit_signed(read<std::int8_t>(what));
        return;
      case Primitive::int16:
        emit_signed(read<std::int16_t>(what));
        return;
      case Primitive::uint16:
        emit_unsigned(read<std::uint16_t>(what));
        return;
      case Primitive::int32:
        emit_signed(read<std::int32_t>(what));
        return;
      case Primitive::uint32:
        emit_unsigned(read<std::uint32_t>(what));
        return;
      case Primitive::int64:
        emit_signed(read<std::int64_t>(what));
        return;
      case Primitive::uint64:
        emit_unsigned(read<std::uint64_t>(what));
        return;
      case Primitive::float32:
        emit_real(static_cast<double>(read<float>(what)));
        return;
      case Primitive::float64:
        emit_real(read<double>(what));
        return;
    }
  }

  void emit_signed(std::int64_t v) {
    Value x;
    x.kind = Value::Kind::signed_integer;
    x.i = v;
    out_.push_back({path_, x});
  }
  void emit_unsigned(std::uint64_t v) {
    Value x;
    x.kind = Value::Kind::unsigned_integer;
    x.u = v;
    out_.push_back({path_, x});
  }
  void emit_real(double v) {
    Value x;
    x.kind = Value::Kind::real;
    x.d = v;
    out_.push_back({path_, x});
  }

  //! Aligns to min(n, the encoding's maximum) from the body's start; returns the new position.
  std::size_t align(std::size_t n) {
    const std::size_t a = std::min(n, max_align_);
    const std::size_t aligned = (pos_ + a - 1) / a * a;
    if (aligned > body_.size()) fail_at(pos_, "needs padding to a " + std::to_string(a) + "-byte boundary, but the sample ends");
    pos_ = aligned;
    return pos_;
  }
  void need(std::size_t n, std::string_view what) {
    if (body_.size() - pos_ < n) {
      fail_at(pos_, std::string(what) + " needs " + std::to_string(n) + " bytes, only " + std::to_string(body_.size() - pos_) + " remain");
    }
  }
  template <typename T>
  T read(std::string_view what) {
    align(sizeof(T));
    need(sizeof(T), what);
    const T v = load<T>(body_.data() + pos_, enc_.little_endian);
    pos_ += sizeof(T);
    return v;
  }

  [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }
  [[noreturn]] void fail_at(std::size_t body_pos, const std::string& what) const {
    throw DecodeError("byte " + std::to_string(body_pos + 4) + " of " + std::to_string(body_.size() + 4) + ": field " +
                      (path_.empty() ? std::string("(the struct)") : path_) + ": " + what);
  }

  const IdlSchema& schema_;
  std::span<const std::byte> body_;
  Encapsulation enc_;
  std::vector<Field>& out_;
  std::size_t max_align_;
  std::size_t pos_ = 0;
  std::string path_;
};

}  // namespace

Encapsulation read_encapsulation(std::span<const std::byte> sample) {
  if (sample.size() < 4) {
    throw DecodeError("byte 0 of " + std::to_string(sample.size()) + ": the sample is shorter than its 4-byte encapsulation header");
  }
  if (sample[0] != std::byte{0}) {
    throw DecodeError("byte 0: encapsulation " + hex2(sample[0], sample[1]) + " is not a CDR encoding this decoder reads");
  }
  Encapsulation e;
  switch (static_cast<unsigned>(sample[1])) {
    case 0x00:
      e.little_endian = false;
      e.xcdr_version = 1;
      break;
    case 0x01:
      e.little_endian = true;
      e.xcdr_version = 1;
      break;
    case 0x06:
      e.little_endian = false;
      e.xcdr_version = 2;
      break;
    case 0x07:
      e.little_endian = true;
      e.xcdr_version = 2;
      break;
    default:
      throw DecodeError("byte 0: encapsulation " + hex2(sample[0], sample[1]) +
                        " is not CDR (00 00/00 01) or PLAIN_CDR2 (00 06/00 07); parameter lists and delimited CDR are not supported");
  }
  e.padding_bytes = static_cast<unsigned>(sample[3]) & 3u;
  return e;
}

StampValue read_stamp(std::span<const std::byte> sample) {
  const Encapsulation e = read_encapsulation(sample);
  if (sample.size() < 20) {
    throw DecodeError("byte 4 of " + std::to_string(sample.size()) + ": too short for the leading TickStamp (tick, time_ns: 16 bytes)");
  }
  return {load<std::int64_t>(sample.data() + 4, e.little_endian), load<std::int64_t>(sample.data() + 12, e.little_endian)};
}

CdrDecoder::CdrDecoder(IdlSchema schema, std::string_view type_name) : schema_(std::move(schema)), root_(schema_.find_struct(type_name)) {
  if (!root_) {
    std::string known;
    for (const auto& [n, s] : schema_.structs()) known += (known.empty() ? "" : ", ") + n;
    throw SchemaError(schema_.source_name() + ": no struct " + std::string(type_name) + " (it defines " + known + ")");
  }
  for (const Member& m : root_->members) {
    if (m.key) key_paths_.push_back(m.name);
  }
}

void CdrDecoder::decode(std::span<const std::byte> sample, std::vector<Field>& out) const {
  out.clear();
  const Encapsulation enc = read_encapsulation(sample);
  Reader r(schema_, sample.subspan(4), enc, out);
  r.structure(*root_);
  const std::size_t left = sample.size() - 4 - r.position();
  if (left > 3) {  // up to 3 bytes pad the sample to a multiple of 4
    throw DecodeError("byte " + std::to_string(r.position() + 4) + " of " + std::to_string(sample.size()) + ": " + std::to_string(left) +
                      " bytes left after the last member of " + root_->name + " (the schema does not describe the sample)");
  }
}

std::vector<Field> CdrDecoder::decode(std::span<const std::byte> sample) const {
  std::vector<Field> out;
  decode(sample, out);
  return out;
}

}  // namespace tecs::cdr
