#include "tecs/cdr/idl_schema.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

namespace tecs::cdr {

std::size_t size_of(Primitive p) {
  switch (p) {
    case Primitive::boolean:
    case Primitive::char8:
    case Primitive::octet:
    case Primitive::int8:
    case Primitive::uint8:
      return 1;
    case Primitive::int16:
    case Primitive::uint16:
      return 2;
    case Primitive::int32:
    case Primitive::uint32:
    case Primitive::float32:
      return 4;
    case Primitive::int64:
    case Primitive::uint64:
    case Primitive::float64:
      return 8;
  }
  return 0;
}

std::string_view name_of(Primitive p) {
  switch (p) {
    case Primitive::boolean:
      return "boolean";
    case Primitive::char8:
      return "char";
    case Primitive::octet:
      return "octet";
    case Primitive::int8:
      return "int8";
    case Primitive::uint8:
      return "uint8";
    case Primitive::int16:
      return "short";
    case Primitive::uint16:
      return "unsigned short";
    case Primitive::int32:
      return "long";
    case Primitive::uint32:
      return "unsigned long";
    case Primitive::int64:
      return "long long";
    case Primitive::uint64:
      return "unsigned long long";
    case Primitive::float32:
      return "float";
    case Primitive::float64:
      return "double";
  }
  return "?";
}

std::string TypeSpec::describe() const {
  switch (kind) {
    case TypeKind::primitive:
      return std::string(name_of(primitive));
    case TypeKind::string:
      return bound ? "string<" + std::to_string(bound) + ">" : "string";
    case TypeKind::sequence:
      return "sequence<" + (element ? element->describe() : std::string("?")) + (bound ? ", " + std::to_string(bound) : "") + ">";
    case TypeKind::structure:
    case TypeKind::enumeration:
      return name;
  }
  return "?";
}

namespace {

struct Token {
  enum Kind { identifier, number, punct, end } kind = end;
  std::string text;
  int line = 0, column = 0;
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  std::vector<Token> tokens() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.line = line_;
      t.column = column_;
      if (pos_ >= text_.size()) {
        t.kind = Token::end;
        out.push_back(t);
        return out;
      }
      const char c = text_[pos_];
      if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        t.kind = Token::identifier;
        while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) t.text += advance();
      } else if (std::isdigit(static_cast<unsigned char>(c))) {
        t.kind = Token::number;
        while (pos_ < text_.size() && std::isalnum(static_cast<unsigned char>(text_[pos_]))) t.text += advance();
      } else if (c == ':' && pos_ + 1 < text_.size() && text_[pos_ + 1] == ':') {
        t.kind = Token::punct;
        t.text = "::";
        advance();
        advance();
      } else if (c == '"') {
        // String literals appear only inside annotation parameters; kept as one token.
        t.kind = Token::punct;
        t.text += advance();
        while (pos_ < text_.size() && text_[pos_] != '"') t.text += advance();
        if (pos_ >= text_.size()) fail(t.line, t.column, "unterminated string literal");
        t.text += advance();
      } else if (std::string_view("{}<>[]();,:@=-+*/|&^~%").find(c) != std::string_view::npos) {
        t.kind = Token::punct;
        t.text = std::string(1, advance());
      } else {
        fail(line_, column_, std::string("unexpected character '") + c + "'");
      }
      out.push_back(t);
    }
  }

  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    throw SchemaError(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
  }

 private:
  char advance() {
    const char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    return c;
  }
  void skip_space_and_comments() {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) advance();
      if (pos_ >= text_.size()) return;
      if (text_.compare(pos_, 2, "//") == 0 || (text_[pos_] == '#' && column_ == first_nonspace_column())) {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (text_.compare(pos_, 2, "/*") == 0) {
        const int l = line_, c = column_;
        advance();
        advance();
        while (pos_ < text_.size() && text_.compare(pos_, 2, "*/") != 0) advance();
        if (pos_ >= text_.size()) fail(l, c, "unterminated /* comment");
        advance();
        advance();
      } else {
        return;
      }
    }
  }
  // A '#' starts a preprocessor line only as the first thing on its line.
  int first_nonspace_column() const {
    std::size_t b = pos_;
    while (b > 0 && text_[b - 1] != '\n') --b;
    int col = 1;
    while (b < pos_ && (text_[b] == ' ' || text_[b] == '\t')) {
      ++b;
      ++col;
    }
    return col;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

// IDL 4 identifiers collide when they differ only in case (IDL 4.2, 7.2.3): compared folded.
std::string folded(std::string_view name) {
  std::string f(name);
  for (char& c : f) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return f;
}

// The first identifier of each type name written in a member's type (a sequence's element's
// too): using it introduces that name into the struct's scope (IDL 4.2, 7.5.2), where no
// member may then collide with it.
void written_type_names(const TypeSpec& t, std::vector<std::string>& out) {
  if (t.kind == TypeKind::sequence && t.element) written_type_names(*t.element, out);
  if (t.kind != TypeKind::structure && t.kind != TypeKind::enumeration) return;
  std::string_view n = t.name;
  if (n.rfind("::", 0) == 0) n.remove_prefix(2);
  out.emplace_back(n.substr(0, n.find("::")));
}

struct Annotation {
  std::string name;
  std::vector<std::string> args;  //!< the parameter tokens, joined per comma
  int line = 0, column = 0;
};

}  // namespace

class IdlParser {
 public:
  IdlParser(std::string_view text, const std::string& source, IdlNames names) : lexer_(text, source), source_(source), names_(names) {
    tokens_ = lexer_.tokens();
  }

  IdlSchema parse() {
    IdlSchema schema;
    schema.source_ = source_;
    while (peek().kind != Token::end) definition(schema);
    resolve(schema);
    return schema;
  }

 private:
  // Where a type reference was written, for resolving it once everything is read.
  struct PendingRef {
    TypeSpec* type;
    std::vector<std::string> scope;  //!< enclosing modules at the point of use
    int line, column;
  };

  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() {
    const Token& t = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool is(const std::string& text, std::size_t ahead = 0) const {
    const Token& t = peek(ahead);
    return t.kind != Token::end && t.text == text;
  }
  [[noreturn]] void fail(const Token& at, const std::string& what) const { lexer_.fail(at.line, at.column, what); }
  const Token& expect(const std::string& text) {
    if (!is(text)) fail(peek(), "expected '" + text + "', found " + found(peek()));
    return next();
  }
  static std::string found(const Token& t) { return t.kind == Token::end ? "the end of the text" : "'" + t.text + "'"; }
  std::string identifier(const std::string& what) {
    if (peek().kind != Token::identifier) fail(peek(), "expected " + what + ", found " + found(peek()));
    return next().text;
  }
  std::uint32_t positive_number(const std::string& what) {
    const Token& t = peek();
    if (t.kind != Token::number) fail(t, "expected " + what + " (a positive integer), found " + found(t));
    next();
    std::uint64_t v = 0;
    for (char c : t.text) {
      if (!std::isdigit(static_cast<unsigned char>(c))) fail(t, what + ": '" + t.text + "' is not a decimal integer");
      v = v * 10 + static_cast<std::uint64_t>(c - '0');
      if (v > 0xFFFFFFFFu) fail(t, what + ": " + t.text + " is too large");
    }
    if (v == 0) fail(t, what + " must be > 0");
    return static_cast<std::uint32_t>(v);
  }
  std::string scoped_prefix() const {
    std::string s;
    for (const auto& m : scope_) s += m + "::";
    return s;
  }

  std::vector<Annotation> annotations() {
    std::vector<Annotation> out;
    while (is("@")) {
      const Token& at = next();
      Annotation a;
      a.line = at.line;
      a.column = at.column;
      a.name = identifier("an annotation name after '@'");
      while (is("::")) {  // @xtypes::key style
        next();
        a.name = identifier("an annotation name");
      }
      if (is("(")) {
        next();
        int depth = 1;
        std::string arg;
        while (depth > 0) {
          const Token& t = next();
          if (t.kind == Token::end) fail(t, "unterminated annotation parameters of @" + a.name);
          if (t.text == "(") ++depth;
          if (t.text == ")" && --depth == 0) break;
          if (t.text == "," && depth == 1) {
            a.args.push_back(arg);
            arg.clear();
          } else {
            arg += t.text;
          }
        }
        if (!arg.empty()) a.args.push_back(arg);
      }
      out.push_back(a);
    }
    return out;
  }

  void definition(IdlSchema& schema) {
    const std::vector<Annotation> notes = annotations();
    const Token& t = peek();
    if (t.kind != Token::identifier) fail(t, "expected a definition (module, struct, enum), found " + found(t));
    if (t.text == "module") {
      next();
      const std::string name = identifier("a module name");
      expect("{");
      scope_.push_back(name);
      while (!is("}")) {
        if (peek().kind == Token::end) fail(peek(), "module " + name + " is not closed ('}' missing)");
        definition(schema);
      }
      next();
      scope_.pop_back();
      expect(";");
    } else if (t.text == "struct") {
      structure(schema, notes);
    } else if (t.text == "enum") {
      enumeration(schema);
    } else {
      fail(t, "'" + t.text + "' is not supported by this IDL reader (modules, structs and enums only)");
    }
  }

  static Extensibility extensibility_of(const std::vector<Annotation>& notes, const IdlParser& self) {
    Extensibility e = Extensibility::final_type;
    for (const auto& a : notes) {
      std::string v;
      if (a.name == "final")
        v = "FINAL";
      else if (a.name == "appendable")
        v = "APPENDABLE";
      else if (a.name == "mutable")
        v = "MUTABLE";
      else if (a.name == "extensibility" && a.args.size() == 1)
        v = a.args[0];
      else
        continue;
      if (v == "FINAL")
        e = Extensibility::final_type;
      else if (v == "APPENDABLE")
        e = Extensibility::appendable;
      else if (v == "MUTABLE")
        e = Extensibility::mutable_type;
      else
        self.lexer_.fail(a.line, a.column, "@extensibility(" + v + "): expected FINAL, APPENDABLE or MUTABLE");
    }
    return e;
  }

  void structure(IdlSchema& schema, const std::vector<Annotation>& notes) {
    const Token& kw = next();  // struct
    StructDef s;
    s.line = kw.line;
    s.extensibility = extensibility_of(notes, *this);
    const Token& name_tok = peek();
    s.name = scoped_prefix() + identifier("a struct name");
    if (is(";")) fail(peek(), "forward declarations are not supported (struct " + s.name + ")");
    if (is(":")) fail(peek(), "struct inheritance is not supported (struct " + s.name + ")");
    expect("{");
    std::set<std::string> names;               // the members', folded
    std::vector<std::string> used_types;       // the type names written in the struct
    std::vector<std::pair<int, int>> type_at;  // where each member's type was written
    while (!is("}")) {
      if (peek().kind == Token::end) fail(peek(), "struct " + s.name + " is not closed ('}' missing)");
      const std::vector<Annotation> member_notes = annotations();
      bool key = false;
      for (const auto& a : member_notes) {
        if (a.name == "key") key = a.args.empty() || a.args[0] == "TRUE" || a.args[0] == "true";
        if (a.name == "optional" || a.name == "external") {
          lexer_.fail(a.line, a.column, "@" + a.name + " members are not supported by this CDR decoder");
        }
      }
      const std::pair<int, int> where{peek().line, peek().column};
      TypeSpec type = type_spec();
      written_type_names(type, used_types);
      for (;;) {
        Member m;
        const Token& decl = peek();
        m.name = identifier("a member name");
        m.line = decl.line;
        m.key = key;
        m.type = type;
        while (is("[")) {
          next();
          m.array_dims.push_back(positive_number("an array dimension"));
          expect("]");
        }
        if (!names.insert(key_of(m.name)).second) {
          fail(decl, "struct " + s.name + ": member " + m.name + " declared twice" +
                         (names_ == IdlNames::idl4_strict ? " (IDL 4: identifiers that differ only in case collide)" : ""));
        }
        for (const auto& used : names_ == IdlNames::idl4_strict ? used_types : std::vector<std::string>{}) {
          if (folded(used) == folded(m.name)) {
            fail(decl, "struct " + s.name + ": member " + m.name + " collides with the type " + used +
                           " used in the same struct (IDL 4: identifiers that differ only in case collide; rename one)");
          }
        }
        s.members.push_back(std::move(m));
        type_at.push_back(where);
        if (is(",")) {
          next();
          continue;
        }
        expect(";");
        break;
      }
    }
    next();  // }
    expect(";");
    if (s.members.empty()) fail(name_tok, "struct " + s.name + " has no members");
    if (schema.structs_.count(s.name) || schema.enums_.count(s.name)) fail(name_tok, s.name + " is defined twice");
    declare(name_tok, s.name);
    const std::string n = s.name;
    schema.structs_.emplace(n, std::move(s));
    // Member type references point into the map's node, which stays put.
    StructDef& stored = schema.structs_.at(n);
    for (std::size_t i = 0; i < stored.members.size(); ++i) collect_refs(&stored.members[i].type, type_at[i]);
  }

  void collect_refs(TypeSpec* t, const std::pair<int, int>& where) {
    if (t->kind == TypeKind::structure || t->kind == TypeKind::enumeration) {
      refs_.push_back({t, scope_, where.first, where.second});
    } else if (t->kind == TypeKind::sequence) {
      // The element is shared and const; copy it so that it can be resolved in place.
      auto copy = std::make_shared<TypeSpec>(*t->element);
      t->element = copy;
      collect_refs(copy.get(), where);
    }
  }

  void enumeration(IdlSchema& schema) {
    next();  // enum
    EnumDef e;
    const Token& name_tok = peek();
    e.name = scoped_prefix() + identifier("an enum name");
    expect("{");
    for (;;) {
      annotations();
      e.enumerators.push_back(identifier("an enumerator"));
      if (is(",")) {
        next();
        continue;
      }
      break;
    }
    expect("}");
    expect(";");
    if (schema.structs_.count(e.name) || schema.enums_.count(e.name)) fail(name_tok, e.name + " is defined twice");
    declare(name_tok, e.name);
    for (const auto& enumerator : e.enumerators) declare(name_tok, scoped_prefix() + enumerator);  // in the enclosing scope
    schema.enums_.emplace(e.name, std::move(e));
  }

  TypeSpec type_spec() { return type_spec_inner(); }

  TypeSpec type_spec_inner() {
    const Token& t = peek();
    TypeSpec s;
    if (t.kind != Token::identifier && !is("::")) fail(t, "expected a type, found " + found(t));
    static const std::map<std::string, Primitive> simple = {
        {"boolean", Primitive::boolean}, {"char", Primitive::char8},  {"octet", Primitive::octet},   {"int8", Primitive::int8},
        {"uint8", Primitive::uint8},     {"int16", Primitive::int16}, {"uint16", Primitive::uint16}, {"int32", Primitive::int32},
        {"uint32", Primitive::uint32},   {"int64", Primitive::int64}, {"uint64", Primitive::uint64}, {"float", Primitive::float32},
        {"double", Primitive::float64},  {"short", Primitive::int16}};
    if (t.text == "unsigned") {
      next();
      if (is("short")) {
        next();
        s.primitive = Primitive::uint16;
      } else if (is("long") && is("long", 1)) {
        next();
        next();
        s.primitive = Primitive::uint64;
      } else if (is("long")) {
        next();
        s.primitive = Primitive::uint32;
      } else {
        fail(peek(), "expected short, long or long long after 'unsigned', found " + found(peek()));
      }
      return s;
    }
    if (t.text == "long") {
      next();
      if (is("double")) fail(t, "long double is not supported");
      if (is("long")) {
        next();
        s.primitive = Primitive::int64;
      } else {
        s.primitive = Primitive::int32;
      }
      return s;
    }
    if (auto it = simple.find(t.text); it != simple.end()) {
      next();
      s.primitive = it->second;
      return s;
    }
    if (t.text == "string") {
      next();
      s.kind = TypeKind::string;
      if (is("<")) {
        next();
        s.bound = positive_number("a string bound");
        expect(">");
      }
      return s;
    }
    if (t.text == "wstring" || t.text == "wchar" || t.text == "any" || t.text == "fixed" || t.text == "map" || t.text == "long_double") {
      fail(t, "'" + t.text + "' is not supported by this CDR decoder");
    }
    if (t.text == "sequence") {
      next();
      expect("<");
      s.kind = TypeKind::sequence;
      s.element = std::make_shared<TypeSpec>(type_spec_inner());
      if (is(",")) {
        next();
        s.bound = positive_number("a sequence bound");
      }
      expect(">");
      return s;
    }
    // A scoped name: [::]a::b::c (struct or enum, resolved later).
    s.kind = TypeKind::structure;
    if (is("::")) {
      next();
      s.name = "::";
    }
    s.name += identifier("a type name");
    while (is("::")) {
      next();
      s.name += "::" + identifier("a type name after '::'");
    }
    return s;
  }

  void resolve(IdlSchema& schema) {
    for (const PendingRef& r : refs_) {
      const std::string& written = r.type->name;
      std::optional<std::string> found_name;
      if (written.rfind("::", 0) == 0) {
        const std::string n = written.substr(2);
        if (schema.structs_.count(n) || schema.enums_.count(n)) found_name = n;
      } else {
        // Innermost scope first, then outward, then the global scope.
        for (std::size_t depth = r.scope.size() + 1; depth-- > 0 && !found_name;) {
          std::string prefix;
          for (std::size_t i = 0; i < depth; ++i) prefix += r.scope[i] + "::";
          const std::string n = prefix + written;
          if (schema.structs_.count(n) || schema.enums_.count(n)) found_name = n;
        }
      }
      if (!found_name) lexer_.fail(r.line, r.column, "unknown type '" + written + "'");
      r.type->name = *found_name;
      r.type->kind = schema.enums_.count(*found_name) ? TypeKind::enumeration : TypeKind::structure;
    }
    // A struct may not contain itself (directly or through nested structs and arrays): CDR of
    // such a type would be infinite. Sequences of itself would be allowed by IDL but are not
    // used; refuse them too, for a bounded decoder.
    for (const auto& [name, s] : schema.structs_) check_not_recursive(schema, name, s, {});
  }

  void check_not_recursive(const IdlSchema& schema, const std::string& root, const StructDef& s, std::vector<std::string> path) const {
    path.push_back(s.name);
    if (path.size() > 64) lexer_.fail(s.line, 1, "struct " + root + " nests more than 64 levels deep");
    for (const auto& m : s.members) {
      const TypeSpec* t = &m.type;
      while (t->kind == TypeKind::sequence) t = t->element.get();
      if (t->kind != TypeKind::structure) continue;
      if (std::find(path.begin(), path.end(), t->name) != path.end()) {
        lexer_.fail(m.line, 1, "struct " + s.name + " contains itself through member " + m.name);
      }
      check_not_recursive(schema, root, schema.structs_.at(t->name), path);
    }
  }

  Lexer lexer_;
  std::string source_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::string> scope_;
  IdlNames names_;
  std::map<std::string, std::string> declared_;  // every scoped name defined, folded (strict) -> as written
  std::string key_of(std::string_view name) const { return names_ == IdlNames::idl4_strict ? folded(name) : std::string(name); }

  // A name defined in a scope (a struct, an enum, an enumerator): none may differ from another
  // of the same scope only in case.
  void declare(const Token& at, const std::string& scoped) {
    const auto [it, fresh] = declared_.emplace(key_of(scoped), scoped);
    if (!fresh) fail(at, scoped + " collides with " + it->second + " (IDL 4: identifiers that differ only in case collide)");
  }
  std::vector<PendingRef> refs_;
};

IdlSchema IdlSchema::parse(std::string_view text, const std::string& source_name, IdlNames names) {
  return IdlParser(text, source_name, names).parse();
}

namespace {
std::string_view strip_global(std::string_view name) { return name.rfind("::", 0) == 0 ? name.substr(2) : name; }
}  // namespace

const StructDef* IdlSchema::find_struct(std::string_view name) const {
  const auto it = structs_.find(std::string(strip_global(name)));
  return it == structs_.end() ? nullptr : &it->second;
}

const EnumDef* IdlSchema::find_enum(std::string_view name) const {
  const auto it = enums_.find(std::string(strip_global(name)));
  return it == enums_.end() ? nullptr : &it->second;
}

}  // namespace tecs::cdr
