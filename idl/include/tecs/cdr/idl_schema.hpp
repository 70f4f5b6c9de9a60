#pragma once
// The types of an OMG IDL text, for tools that decode CDR by the schema a recording stores
// (tecs export, tecs verify) rather than by compiled-in types. It reads the subset of IDL 4 the
// TECS topics use, and refuses anything else naming the line and column:
//
//   - modules (nested), `struct` with members, `enum`;
//   - annotations: @final, @appendable, @mutable, @extensibility(FINAL|APPENDABLE|MUTABLE),
//     @key (on members), others (@topic, @nested, @default(...), ...) read and ignored;
//   - member types: boolean, char, octet, short, unsigned short, long, unsigned long,
//     long long, unsigned long long, float, double, int8..uint64, string, string<N>,
//     sequence<T>, sequence<T, N>, a struct or enum by (scoped) name;
//   - fixed arrays (`double position_m[3];`, several dimensions), several declarators per line;
//   - // and /* */ comments, preprocessor lines (#include, #pragma) skipped.
//
// A struct without an extensibility annotation is final, as Cyclone's idlc makes it (the
// XTypes default would be appendable; for XCDR1 the encoding is the same). Type names are
// resolved by IDL scoping (the enclosing modules, innermost first) once the whole text is read,
// and stored fully qualified: "tecs::msg::TickStamp".

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tecs::cdr {

//! An IDL text that cannot be read: what() is `SOURCE:LINE:COL: message`.
class SchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Primitive : std::uint8_t { boolean, char8, octet, int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };
//! Size in CDR [byte] (also its natural alignment).
std::size_t size_of(Primitive p);
//! "double", "unsigned long", ...
std::string_view name_of(Primitive p);

enum class TypeKind { primitive, string, sequence, structure, enumeration };

struct TypeSpec {
  TypeKind kind = TypeKind::primitive;
  Primitive primitive = Primitive::int32;   //!< kind == primitive
  std::string name;                         //!< structure, enumeration: fully qualified once resolved
  std::shared_ptr<const TypeSpec> element;  //!< sequence: the element type
  std::uint32_t bound = 0;                  //!< string, sequence: the bound (0: unbounded)
  //! "double", "sequence<double>", "tecs::msg::TickStamp", ...
  std::string describe() const;
};

struct Member {
  std::string name;
  TypeSpec type;
  std::vector<std::uint32_t> array_dims;  //!< fixed array dimensions, outermost first (empty: not an array)
  bool key = false;
  int line = 0;
};

enum class Extensibility { final_type, appendable, mutable_type };

struct StructDef {
  std::string name;  //!< fully qualified
  Extensibility extensibility = Extensibility::final_type;
  std::vector<Member> members;
  int line = 0;
};

struct EnumDef {
  std::string name;  //!< fully qualified
  std::vector<std::string> enumerators;
};

//! How strictly names are held to IDL 4: as Cyclone's idlc takes them (case-sensitive: the
//! schemas recordings carry, ours of earlier builds among them), or as IDL 4.2 says
//! (identifiers that differ only in case collide, 7.2.3, also with a type name used in the same
//! struct, 7.5.2): what a strict compiler of another vendor's DDS needs.
enum class IdlNames { case_sensitive, idl4_strict };

class IdlSchema {
 public:
  //! Reads `text`; `source_name` stands for the file in messages. Throws SchemaError.
  static IdlSchema parse(std::string_view text, const std::string& source_name, IdlNames names = IdlNames::case_sensitive);

  //! The struct of that name ("tecs::msg::TickStamp", with or without a leading "::"), or nullptr.
  const StructDef* find_struct(std::string_view name) const;
  const EnumDef* find_enum(std::string_view name) const;
  const std::map<std::string, StructDef>& structs() const { return structs_; }
  const std::string& source_name() const { return source_; }

 private:
  std::string source_;
  std::map<std::string, StructDef> structs_;
  std::map<std::string, EnumDef> enums_;
  friend class IdlParser;
};

}  // namespace tecs::cdr
