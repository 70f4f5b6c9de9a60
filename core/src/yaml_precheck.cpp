#include "tecs/core/yaml_precheck.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>
#include <vector>

#include "tecs/core/yaml_reader.hpp"

namespace tecs::core {

namespace {
constexpr int kNoPlainScalar = -2;

struct ScanState {
  int flow_depth = 0;     //!< open [ and { outside quotes
  char quote = 0;         //!< ' or " while inside a quoted scalar (across lines)
  int block_indent = -1;  //!< >= 0: inside a block scalar's content, its header line's indentation
  //! the line's first text after a closed quoted scalar or flow collection outside [ ] { } but ':' or a comment
  std::size_t after_node = std::string_view::npos;
  const char* node_kind = "";  //!< what closed there: "a quoted value" or "a [ ] or { } collection"
  //! the line's last mapping indicator (': ' or a ':' ending the line) outside quotes and [ ] { }
  std::size_t mapping_colon = std::string_view::npos;
  //! the columns of the block collections (sequences, maps) open at the line: yaml-cpp's indents
  std::vector<int> block_columns;
  //! after a line that ends in a plain scalar: the column of the collection holding it (-1 at a
  //! document's root), and a line indented past it continues that scalar; else kNoPlainScalar
  int plain_owner = kNoPlainScalar;
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::size_t skip_blanks(std::string_view line, std::size_t i) {
  while (i < line.size() && is_blank(line[i])) ++i;
  return i;
}

std::size_t indentation(std::string_view line) { return skip_blanks(line, 0); }

//! Whether the line, read up to a comment, ends with a block scalar header (| or >, with
//! chomping and indentation indicators).
bool opens_block_scalar(std::string_view line) {
  std::size_t end = line.size();
  while (end > 0 && is_blank(line[end - 1])) --end;
  std::size_t i = end;
  while (i > 0 && (line[i - 1] == '+' || line[i - 1] == '-' || (line[i - 1] >= '1' && line[i - 1] <= '9'))) --i;
  if (i == 0 || (line[i - 1] != '|' && line[i - 1] != '>')) return false;
  return i == 1 || is_blank(line[i - 2]);
}

//! Whether a node begins at line[i], so that a quote there opens a quoted scalar and a [ or {
//! a flow collection: first on the line, after the "- ", "? " or ": " indicators or a node's
//! properties (a tag, an anchor), or in a flow collection after [ { , :. A quote or bracket
//! inside a plain scalar is a character of it: `?":` is the plain key `?"`, `x[` the plain
//! `x[` (scenario_fuzz found yaml-cpp looping on a ',' beginning the next line of each, which
//! this check took for the inside of a quoted scalar, then of a flow collection).
bool begins_node(std::string_view line, std::size_t i, int flow_depth) {
  std::size_t j = i;
  while (j > 0 && is_blank(line[j - 1])) --j;
  if (j == 0) return true;
  const char before = line[j - 1];
  if (flow_depth > 0 && std::string_view("[{,:").find(before) != std::string_view::npos) return true;
  if (j == i) return false;  // no space between: inside a plain scalar
  if (before == ':') return true;
  const bool indicator_alone = j == 1 || is_blank(line[j - 2]);
  if ((before == '-' || before == '?') && indicator_alone) return true;
  std::size_t word = j;  // the word before the blanks: a property when it begins with ! or &
  while (word > 0 && !is_blank(line[word - 1])) --word;
  return (line[word] == '!' || line[word] == '&') && begins_node(line, word, flow_depth);
}

//! Outside a flow collection a quoted scalar, as a flow collection, is a whole node: after its
//! closing quote or bracket (at line[i - 1]) come only blanks, then ':' (it was a key), a
//! comment or the line's end. The position of anything else, or npos. YAML refuses such text;
//! yaml-cpp loops forever on "''," and on "'a' &b, c", allocates without end on
//! "''''''&',:''''", and loops on "[a]," (scenario_fuzz).
std::size_t text_after_node(std::string_view line, std::size_t i) {
  const std::size_t next = skip_blanks(line, i);
  if (next == line.size() || line[next] == ':' || (line[next] == '#' && next > i)) return std::string_view::npos;
  return next;
}

void note_text_after_node(std::string_view line, std::size_t i, const char* kind, ScanState& s) {
  if (s.after_node != std::string_view::npos) return;
  s.after_node = text_after_node(line, i);
  s.node_kind = kind;
}

//! Moves the state across one line's characters (quotes, flow brackets, mapping indicators);
//! returns the line up to its comment. A continuation line of a plain scalar is text: a quote or
//! bracket there opens nothing (`a: b` then `  [x`, where yaml-cpp reads "b [x").
std::string_view scan(std::string_view line, bool continuation, ScanState& s) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (s.quote) {
      if (c == s.quote) {
        if (s.quote == '\'' && i + 1 < line.size() && line[i + 1] == '\'')
          ++i;  // '' inside '...'
        else {
          s.quote = 0;
          if (s.flow_depth == 0) note_text_after_node(line, i + 1, "a quoted value", s);
        }
      } else if (c == '\\' && s.quote == '"') {
        ++i;
      }
    } else if (c == '#' && (i == 0 || is_blank(line[i - 1]))) {
      return line.substr(0, i);
    } else if (continuation) {
      // text
    } else if (c == '\'' || c == '"') {
      if (begins_node(line, i, s.flow_depth)) s.quote = c;
    } else if ((c == '[' || c == '{') && (s.flow_depth > 0 || begins_node(line, i, s.flow_depth))) {
      ++s.flow_depth;
    } else if ((c == ']' || c == '}') && s.flow_depth > 0) {
      if (--s.flow_depth == 0) note_text_after_node(line, i + 1, "a [ ] or { } collection", s);
    } else if (c == ':' && s.flow_depth == 0 && (i + 1 == line.size() || is_blank(line[i + 1]))) {
      s.mapping_colon = i;
    }
  }
  return line;
}

//! Past a document marker (--- or ...) at the start of the line and the blanks after it; 0 if none.
std::size_t after_document_marker(std::string_view line) {
  const std::string_view marker = line.substr(0, 3);
  if ((marker != "---" && marker != "...") || (line.size() > 3 && !is_blank(line[3]))) return 0;
  return skip_blanks(line, 3);
}

//! Past a node's properties at line[i] and the blanks after each: tags (!x, !!x, !<verbatim>)
//! and anchors (&x), whose names end at a blank or a flow indicator.
std::size_t skip_properties(std::string_view line, std::size_t i) {
  while (i < line.size() && (line[i] == '!' || line[i] == '&')) {
    if (line[i] == '!' && i + 1 < line.size() && line[i + 1] == '<') {
      const std::size_t close = line.find('>', i);
      i = close == std::string_view::npos ? line.size() : close + 1;
    } else {
      ++i;
      while (i < line.size() && !is_blank(line[i]) && std::string_view(",[]{}").find(line[i]) == std::string_view::npos) ++i;
    }
    i = skip_blanks(line, i);
  }
  return i;
}

//! Where a node's content starts on the line: after indentation or a document marker, and any
//! "- ", "? ", ": " indicators and properties. yaml-cpp loops on a ',' there, at the top level
//! after a property ("!t ,", "&a,") or a marker ("--- ,") too (scenario_fuzz: "!,\xF0").
struct NodeStart {
  std::size_t node = 0;                               //!< the node's first character, its properties included
  std::size_t content = 0;                            //!< its first character past them (or the line's end)
  std::size_t explicit_key = std::string_view::npos;  //!< a "? " indicator on the way, if any
  std::vector<int> indicator_columns;                 //!< of each "- ", "? ", ": " on the way
};

NodeStart node_start(std::string_view line) {
  NodeStart n;
  std::size_t i = std::max(indentation(line), after_document_marker(line));
  n.node = i;
  for (std::size_t before = std::string_view::npos; i != before;) {
    before = i;
    while (i < line.size() && (line[i] == '-' || line[i] == '?' || line[i] == ':') && (i + 1 == line.size() || is_blank(line[i + 1]))) {
      if (line[i] == '?' && n.explicit_key == std::string_view::npos) n.explicit_key = i;
      n.indicator_columns.push_back(static_cast<int>(i));
      i = skip_blanks(line, i + 1);
    }
    const std::size_t properties = i;
    i = skip_properties(line, i);
    if (i != before) n.node = properties;
  }
  n.content = i;
  return n;
}
[[noreturn]] void refuse_text_after_node(std::string_view line, const ScanState& s, int line_number, const std::string& file) {
  const char c = line[s.after_node];
  std::string message = "'";
  message += c;
  message += "' after ";
  message += s.node_kind;
  message += " outside [ ] or { }";
  message += c == ',' ? " (a list written without its brackets?)" : " (it ends its node: only ':' or a comment may follow)";
  throw YamlError(file, line_number, static_cast<int>(s.after_node) + 1, "", message);
}

//! YAML allows tab, line feed and carriage return of the C0 controls, and not DEL (YAML 1.2,
//! c-printable); yaml-cpp looped forever on "\0\0\0," (scenario_fuzz).
void refuse_control_characters(const std::string& text, const std::string& file) {
  int line = 1;
  int column = 1;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", c);
      throw YamlError(file, line, column, "", std::string("control character ") + code + " is not allowed in YAML (a binary file?)");
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

//! Whether the line ends in a plain scalar (its last node not quoted, a flow
//! collection, an alias, a block scalar header or empty, and no comment after it).
bool ends_in_plain_scalar(std::string_view line, std::string_view code, const NodeStart& at, const ScanState& s) {
  if (code.size() != line.size() || s.quote || s.flow_depth > 0) return false;
  const std::size_t value = s.mapping_colon != std::string_view::npos ? s.mapping_colon + 1 : at.content;
  const std::size_t first = skip_properties(line, skip_blanks(line, value));
  if (first == line.size() || (first == 0 && line[0] == '%')) return false;  // empty, or a directive
  return std::string_view("'\"[{|>*").find(line[first]) == std::string_view::npos;
}

//! yaml-cpp's indents after a line that starts outside quotes and [ ] { }: the collections
//! indented past its first character close; its "- " indicators and its key, if it has one,
//! open or continue theirs.
void track_block_columns(std::string_view line, const NodeStart& at, ScanState& s) {
  const int indent = static_cast<int>(indentation(line));
  while (!s.block_columns.empty() && s.block_columns.back() > indent) s.block_columns.pop_back();
  const auto open = [&s](int column) {
    if (s.block_columns.empty() || column > s.block_columns.back()) s.block_columns.push_back(column);
  };
  for (const int column : at.indicator_columns) open(column);
  if (s.mapping_colon != std::string_view::npos) open(static_cast<int>(at.node));
}

void refuse_node_start(std::string_view line, const NodeStart& at, int line_number, const std::string& file) {
  if (at.content < line.size() && line[at.content] == ',') {
    throw YamlError(file, line_number, static_cast<int>(at.content) + 1, "",
                    "',' cannot begin a value outside [ ] or { } (a stray comma? the list or map it belongs to is not open)");
  }
  if (at.explicit_key != std::string_view::npos) {
    throw YamlError(file, line_number, static_cast<int>(at.explicit_key) + 1, "",
                    "explicit keys ('? ') are not used in TECS files (write 'key: value')");
  }
}

//! Outside a block scalar's content: refuses what hangs yaml-cpp on the line and moves the state.
void check_structure(std::string_view line, std::size_t indent, int line_number, const std::string& file, ScanState& s) {
  const bool outside = !s.quote && s.flow_depth == 0;
  const bool blank = indent == line.size();
  if (outside && after_document_marker(line) > 0) {  // a new document: its root opens nothing yet
    s.block_columns.clear();
    s.plain_owner = kNoPlainScalar;
  }
  const bool continuation = outside && !blank && s.plain_owner != kNoPlainScalar && static_cast<int>(indent) > s.plain_owner;
  if (outside && !blank && !continuation) s.plain_owner = kNoPlainScalar;
  const NodeStart at = outside ? node_start(line) : NodeStart{};
  if (outside) refuse_node_start(line, at, line_number, file);
  s.after_node = std::string_view::npos;
  s.mapping_colon = std::string_view::npos;
  const std::string_view code = scan(line, continuation, s);
  if (s.after_node != std::string_view::npos) refuse_text_after_node(line, s, line_number, file);
  if (continuation) {
    if (code.size() != line.size()) s.plain_owner = kNoPlainScalar;  // a comment ends the scalar
    return;
  }
  if (outside && !blank && line[indent] != '#') {
    track_block_columns(line, at, s);
    if (ends_in_plain_scalar(line, code, at, s)) s.plain_owner = s.block_columns.empty() ? -1 : s.block_columns.back();
  }
  if (outside && !s.quote && s.flow_depth == 0 && opens_block_scalar(code)) s.block_indent = static_cast<int>(indent);
}

void check_line(std::string_view line, int line_number, const std::string& file, ScanState& s) {
  const std::size_t indent = indentation(line);
  if (s.block_indent >= 0 && (indent == line.size() || static_cast<int>(indent) > s.block_indent))
    return;  // a block scalar's content: any text
  s.block_indent = -1;
  check_structure(line, indent, line_number, file, s);
}
}  // namespace

void refuse_yaml_that_hangs_the_parser(const std::string& text, const std::string& file) {
  refuse_control_characters(text, file);
  ScanState s;
  std::size_t start = 0;
  for (int line_number = 1; start <= text.size(); ++line_number) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    check_line(line, line_number, file, s);
    if (end == text.size()) break;
    start = end + 1;
  }
}

}  // namespace tecs::core
