#include "tecs/core/yaml_reader.hpp"
#include "tecs/core/yaml_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>
#include <utility>

#include <yaml-cpp/yaml.h>

namespace tecs::core {

namespace {

std::string locate(const std::string& file, int line, int column, const std::string& key, const std::string& message) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + message;
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Edit distance (insertions, deletions, substitutions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::string x = lower(a);
  const std::string y = lower(b);
  std::vector<std::size_t> row(y.size() + 1);
  for (std::size_t j = 0; j <= y.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= x.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= y.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (x[i - 1] == y[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[y.size()];
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// A plain (unquoted, untagged) scalar, or one tagged as a number: something that may be read
// as a number or a boolean. Quoted scalars carry the tag "!", `!!str 5` its own tag.
bool is_plain_or_numeric(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:bool";
}

bool is_non_finite_spelling(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  const std::string l = lower(s);
  return l == ".nan" || l == ".inf" || l == "nan" || l == "inf" || l == "infinity";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

YamlError::YamlError(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(locate(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(std::move(message)) {}

bool Bounds::contains(double x) const {
  if (low && (low_inclusive ? x < *low : x <= *low)) return false;
  if (high && (high_inclusive ? x > *high : x >= *high)) return false;
  return true;
}

std::string Bounds::describe(std::string_view unit) const {
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  if (low && high) {
    return "in " + std::string(low_inclusive ? "[" : "(") + format_number(*low) + ", " + format_number(*high) +
           (high_inclusive ? "]" : ")") + u;
  }
  if (low) return (low_inclusive ? ">= " : "> ") + format_number(*low) + u;
  if (high) return (high_inclusive ? "<= " : "< ") + format_number(*high) + u;
  return "any finite number" + (u.empty() ? "" : ", in" + u);
}

std::string did_you_mean(std::string_view given, const std::vector<std::string>& names) {
  const std::string* best = nullptr;
  std::size_t best_distance = 1 + given.size() / 4;  // the largest typo still worth suggesting
  for (const std::string& name : names) {
    // A key written without its unit suffix ("altitude" for "altitude_km") is a typo too.
    const bool unit_missing = name.size() > given.size() && lower(name).starts_with(lower(given) + "_");
    const std::size_t d = unit_missing ? 1 : edit_distance(given, name);
    if (d <= best_distance && (best == nullptr || d < best_distance)) {
      best = &name;
      best_distance = d;
    }
  }
  return best ? "; did you mean '" + *best + "'?" : "";
}

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

// ---------------------------------------------------------------------------------------------

struct YamlNode::Impl {
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  std::string path;
  int line = 0;
  int column = 0;
};

namespace {

// A node of the document at `path`. `fallback` is the location to use when the node has none
// of its own: a value left empty ("key:") is reported at its key.
std::shared_ptr<const YamlNode::Impl> make_impl(const YAML::Node& node, std::shared_ptr<const std::string> file, std::string path,
                                                const YAML::Mark& fallback) {
  const YAML::Mark mark = (node.IsNull() || node.Mark().is_null()) ? fallback : node.Mark();
  auto impl = std::make_shared<YamlNode::Impl>();
  impl->node = node;
  impl->file = std::move(file);
  impl->path = std::move(path);
  impl->line = mark.is_null() ? 0 : mark.line + 1;
  impl->column = mark.is_null() ? 0 : mark.column + 1;
  return impl;
}

}  // namespace

YamlNode::YamlNode(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

YamlNode YamlNode::parse(const std::string& text, const std::string& file) {
  refuse_yaml_that_hangs_the_parser(text, file);  // yaml-cpp 0.7 loops forever on it (yaml_precheck.hpp)
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 0 : e.mark.column + 1;
    throw YamlError(file, line, column, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw YamlError(file, 0, 0, "", std::string("YAML error: ") + e.what());
  }
  if (documents.empty()) throw YamlError(file, 0, 0, "", "holds no YAML document (the file is empty)");
  if (documents.size() > 1) {
    throw YamlError(file, documents[1].Mark().line + 1, documents[1].Mark().column + 1, "",
                    "holds " + std::to_string(documents.size()) + " YAML documents ('---'); one is expected");
  }
  YAML::Mark start;
  start.line = 0;
  start.column = 0;
  return YamlNode(make_impl(documents[0], std::make_shared<const std::string>(file), "", start));
}

const std::string& YamlNode::file() const { return *impl_->file; }
const std::string& YamlNode::path() const { return impl_->path; }
int YamlNode::line() const { return impl_->line; }
int YamlNode::column() const { return impl_->column; }

bool YamlNode::is_null() const { return impl_->node.IsNull(); }
bool YamlNode::is_scalar() const { return impl_->node.IsScalar(); }
bool YamlNode::is_list() const { return impl_->node.IsSequence(); }
bool YamlNode::is_map() const { return impl_->node.IsMap(); }

std::string YamlNode::kind() const {
  const YAML::Node& n = impl_->node;
  if (n.IsNull()) return "no value";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  if (!is_plain_or_numeric(n)) return "the string \"" + n.Scalar() + "\"";
  return n.Scalar();
}

void YamlNode::fail(const std::string& message) const { throw YamlError(file(), line(), column(), path(), message); }

double YamlNode::as_number(const Bounds& bounds, std::string_view unit) const {
  const bool unbounded = !bounds.low && !bounds.high;
  const std::string wanted =
      unbounded ? "a finite number" + (unit.empty() ? "" : " in " + std::string(unit)) : "a number " + bounds.describe(unit);
  const YAML::Node& n = impl_->node;
  if (!n.IsScalar() || !is_plain_or_numeric(n)) fail("must be " + wanted + ", got " + kind());
  std::string_view text = n.Scalar();
  if (is_non_finite_spelling(text)) fail("must be " + wanted + " (finite), got " + n.Scalar());
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) fail("must be " + wanted + " (finite), got " + n.Scalar());
  if (error != std::errc() || end != text.data() + text.size()) fail("must be " + wanted + ", got " + n.Scalar());
  if (!std::isfinite(value)) fail("must be " + wanted + " (finite), got " + n.Scalar());
  if (!bounds.contains(value)) fail("must be " + bounds.describe(unit) + ", got " + n.Scalar());
  return value;
}

long long YamlNode::as_integer(const Bounds& bounds, std::string_view unit) const {
  const std::string wanted = "a whole number" + (!bounds.low && !bounds.high ? "" : " " + bounds.describe(unit));
  const YAML::Node& n = impl_->node;
  if (!n.IsScalar() || !is_plain_or_numeric(n)) fail("must be " + wanted + ", got " + kind());
  std::string_view text = n.Scalar();
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) fail("must be " + wanted + ", got " + n.Scalar());
  if (!bounds.contains(static_cast<double>(value))) fail("must be " + bounds.describe(unit) + ", got " + n.Scalar());
  return value;
}

bool YamlNode::as_bool() const {
  const YAML::Node& n = impl_->node;
  if (n.IsScalar() && is_plain_or_numeric(n)) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("must be true or false, got " + kind());
}

std::string YamlNode::as_string() const {
  const YAML::Node& n = impl_->node;
  if (!n.IsScalar()) fail("must be a text value, got " + kind());
  if (n.Scalar().empty()) fail("must not be empty");
  return n.Scalar();
}

std::array<double, 3> YamlNode::as_vector3(const Bounds& bounds, std::string_view unit) const {
  const std::string wanted = "a list of 3 numbers [x, y, z]" + (unit.empty() ? "" : " in " + std::string(unit));
  if (!is_list()) fail("must be " + wanted + ", got " + kind());
  const std::vector<YamlNode> items = as_list();
  if (items.size() != 3) fail("must be " + wanted + ", got a list of " + std::to_string(items.size()));
  return {items[0].as_number(bounds, unit), items[1].as_number(bounds, unit), items[2].as_number(bounds, unit)};
}

std::vector<YamlNode> YamlNode::as_list() const {
  if (!is_list()) fail("must be a list, got " + kind());
  std::vector<YamlNode> items;
  const YAML::Node& n = impl_->node;
  YAML::Mark here;
  here.line = line() - 1;
  here.column = column() - 1;
  for (std::size_t i = 0; i < n.size(); ++i) {
    items.emplace_back(make_impl(n[i], impl_->file, path() + "[" + std::to_string(i) + "]", here));
  }
  return items;
}

YamlMap YamlNode::as_map() const { return YamlMap(*this); }

std::size_t YamlNode::as_choice_index(const std::vector<std::string_view>& names) const {
  const std::string given = as_string();
  std::vector<std::string> accepted;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (given == names[i]) return i;
    accepted.emplace_back(names[i]);
  }
  fail("must be one of " + join(accepted) + ", got '" + given + "'" + did_you_mean(given, accepted));
}

// ---------------------------------------------------------------------------------------------

YamlMap::YamlMap(const YamlNode& node) : node_(node) {
  if (!node.is_map()) node.fail("must be a map of keys, got " + node.kind());
  const YAML::Node& n = node.impl_->node;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const bool named = it->first.IsScalar() && !it->first.Scalar().empty();
    const std::string key = named ? it->first.Scalar() : "";
    const std::string path = named ? child_path(node.path(), key) : node.path();
    const YamlNode key_node(make_impl(it->first, node.impl_->file, path, it->first.Mark()));
    if (!named) key_node.fail("a key must be a plain name");
    for (const Entry& e : entries_) {
      if (e.key == key) key_node.fail("duplicate key (first given at line " + std::to_string(e.key_node.line()) + ")");
    }
    entries_.push_back({key, key_node, YamlNode(make_impl(it->second, node.impl_->file, path, it->first.Mark()))});
  }
}

std::optional<YamlNode> YamlMap::find(std::string_view key) {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.emplace_back(key);
  for (const Entry& e : entries_) {
    if (e.key == key) return e.value;
  }
  return std::nullopt;
}

bool YamlMap::has(std::string_view key) { return find(key).has_value(); }

void YamlMap::fail_missing(std::string_view key, const std::string& wanted) const {
  std::string message = "missing required key" + (wanted.empty() ? "" : "; expected " + wanted);
  for (const Entry& e : entries_) {
    if (!did_you_mean(e.key, {std::string(key)}).empty()) {
      message += " (is '" + e.key + "' on line " + std::to_string(e.key_node.line()) + " a misspelling of it?)";
      break;
    }
  }
  throw YamlError(node_.file(), node_.line(), node_.column(), child_path(node_.path(), key), message);
}

void YamlMap::fail(std::string_view key, const std::string& message) {
  if (const std::optional<YamlNode> n = find(key)) n->fail(message);
  throw YamlError(node_.file(), node_.line(), node_.column(), child_path(node_.path(), key), message + " (default)");
}

YamlNode YamlMap::required(std::string_view key) {
  std::optional<YamlNode> n = find(key);
  if (!n) fail_missing(key, "");
  return *n;
}

double YamlMap::number(std::string_view key, const Bounds& bounds, std::string_view unit) {
  const std::optional<YamlNode> n = find(key);
  if (!n) fail_missing(key, "a number " + bounds.describe(unit));
  return n->as_number(bounds, unit);
}

double YamlMap::number_or(std::string_view key, double fallback, const Bounds& bounds, std::string_view unit) {
  return optional_number(key, bounds, unit).value_or(fallback);
}

std::optional<double> YamlMap::optional_number(std::string_view key, const Bounds& bounds, std::string_view unit) {
  const std::optional<YamlNode> n = find(key);
  if (!n) return std::nullopt;
  return n->as_number(bounds, unit);
}

long long YamlMap::integer_or(std::string_view key, long long fallback, const Bounds& bounds, std::string_view unit) {
  const std::optional<YamlNode> n = find(key);
  return n ? n->as_integer(bounds, unit) : fallback;
}

bool YamlMap::boolean(std::string_view key) {
  const std::optional<YamlNode> n = find(key);
  if (!n) fail_missing(key, "true or false");
  return n->as_bool();
}

bool YamlMap::boolean_or(std::string_view key, bool fallback) {
  const std::optional<YamlNode> n = find(key);
  return n ? n->as_bool() : fallback;
}

std::string YamlMap::string(std::string_view key) {
  const std::optional<YamlNode> n = find(key);
  if (!n) fail_missing(key, "a text value");
  return n->as_string();
}

std::string YamlMap::string_or(std::string_view key, const std::string& fallback) { return optional_string(key).value_or(fallback); }

std::optional<std::string> YamlMap::optional_string(std::string_view key) {
  const std::optional<YamlNode> n = find(key);
  if (!n) return std::nullopt;
  return n->as_string();
}

std::array<double, 3> YamlMap::vector3(std::string_view key, const Bounds& bounds, std::string_view unit) {
  const std::optional<YamlNode> n = find(key);
  if (!n) fail_missing(key, "a list of 3 numbers [x, y, z]");
  return n->as_vector3(bounds, unit);
}

std::vector<YamlNode> YamlMap::list(std::string_view key) {
  const std::optional<YamlNode> n = find(key);
  if (!n) fail_missing(key, "a list");
  return n->as_list();
}

std::vector<YamlMap::Entry> YamlMap::entries() {
  for (const Entry& e : entries_) find(e.key);
  return entries_;
}

void YamlMap::finish() const {
  for (const Entry& e : entries_) {
    if (std::find(asked_.begin(), asked_.end(), e.key) != asked_.end()) continue;
    e.key_node.fail("unknown key" + did_you_mean(e.key, asked_) + " (accepted here: " + join(asked_) + ")");
  }
}

}  // namespace tecs::core
