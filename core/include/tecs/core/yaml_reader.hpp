#pragma once
// A small schema-checking reader over a parsed YAML document.
//
// It walks the document keeping, for every value, the file it came from, its 1-based line and
// column, and its key path (`bodies[1].mass_kg`), so that every refusal can say where it is:
//
//     scenarios/bad.yaml:12:5: bodies[1].mass_kg: must be > 0 kg, got -5
//
// Typed getters refuse wrong types (a quoted string or a map where a number is wanted),
// non-finite numbers (.nan, .inf, nan, inf) and values out of their Bounds. A YamlMap remembers
// which keys the caller asked for; finish() then refuses every other key of the map, with a
// "did you mean" when an accepted key is spelled alike.
//
// yaml-cpp stays out of this header: YamlNode is a cheap, copyable handle onto a node of a
// document it keeps alive.

#include <array>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tecs::core {

//! A refused input: where it is (file, 1-based line and column, key path) and what is wrong.
//! what() reads `FILE:LINE:COL: KEY: message`; the line and column are left out when unknown
//! (0), and the key when it is the document itself ("").
class YamlError : public std::runtime_error {
 public:
  YamlError(std::string file, int line, int column, std::string key, std::string message);

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }      //!< 1-based; 0 when unknown
  int column() const noexcept { return column_; }  //!< 1-based; 0 when unknown
  const std::string& key() const noexcept { return key_; }
  const std::string& message() const noexcept { return message_; }  //!< without the location

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

//! The accepted interval of a number, each end open, closed or absent.
struct Bounds {
  std::optional<double> low;
  std::optional<double> high;
  bool low_inclusive = true;
  bool high_inclusive = true;

  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::nullopt, false, true}; }          //!< > 0
  static Bounds non_negative() { return {0.0, std::nullopt, true, true}; }       //!< >= 0
  static Bounds at_least(double a) { return {a, std::nullopt, true, true}; }     //!< >= a
  static Bounds closed(double a, double b) { return {a, b, true, true}; }        //!< [a, b]
  static Bounds open(double a, double b) { return {a, b, false, false}; }        //!< (a, b)
  static Bounds closed_open(double a, double b) { return {a, b, true, false}; }  //!< [a, b)
  static Bounds open_closed(double a, double b) { return {a, b, false, true}; }  //!< (a, b]

  bool contains(double x) const;
  //! "> 0 kg", ">= 100 km", "in [0, 180] deg", "in (0, 1)", "any finite number".
  std::string describe(std::string_view unit) const;
};

//! "; did you mean 'mass_kg'?" when one of `names` is spelled like `given`, else "".
std::string did_you_mean(std::string_view given, const std::vector<std::string>& names);

//! A number as messages show it: 12 significant digits, no trailing zeros (0.1, 112300, 1e-06).
std::string format_number(double x);

//! One named value of a choice (an enum read from its name).
template <class E>
struct Choice {
  std::string_view name;
  E value;
};

class YamlMap;

//! A value of the document, with its location. Copies share the document.
class YamlNode {
 public:
  //! Parses one YAML document. A syntax error, an empty text or several documents are a
  //! YamlError at `file` (and the line of the fault).
  static YamlNode parse(const std::string& text, const std::string& file);

  const std::string& file() const;
  const std::string& path() const;  //!< key path, "" for the document itself
  int line() const;                 //!< 1-based
  int column() const;               //!< 1-based

  bool is_null() const;  //!< "key:" with no value, or "~"
  bool is_scalar() const;
  bool is_list() const;
  bool is_map() const;
  //! What the value is, for messages: "a list", "a map", "no value", the string "5" (quoted),
  //! or a plain scalar's own text.
  std::string kind() const;

  //! Throws a YamlError at this node.
  [[noreturn]] void fail(const std::string& message) const;

  // Conversions. Each refuses a value of another kind with a message naming what is wanted.
  double as_number(const Bounds& bounds, std::string_view unit) const;  //!< finite, within bounds
  long long as_integer(const Bounds& bounds, std::string_view unit) const;
  bool as_bool() const;                                                                 //!< true or false
  std::string as_string() const;                                                        //!< any scalar; empty refused
  std::array<double, 3> as_vector3(const Bounds& bounds, std::string_view unit) const;  //!< [x, y, z]
  std::vector<YamlNode> as_list() const;
  YamlMap as_map() const;
  //! Index into `names` of this value; refuses other names, listing the accepted ones.
  std::size_t as_choice_index(const std::vector<std::string_view>& names) const;
  template <class E>
  E as_choice(std::initializer_list<Choice<E>> choices) const;

  struct Impl;  //!< opaque: the yaml-cpp node and its location (yaml_reader.cpp)
  explicit YamlNode(std::shared_ptr<const Impl> impl);

 private:
  std::shared_ptr<const Impl> impl_;
  friend class YamlMap;
};

//! A map of the document being read. Every key asked for (found or not) counts as accepted;
//! finish() refuses the keys that were not asked for. Duplicate keys are refused at once.
class YamlMap {
 public:
  explicit YamlMap(const YamlNode& node);  //!< refuses a node that is not a map

  const YamlNode& node() const { return node_; }

  //! Whether `key` is present (and accepts it).
  bool has(std::string_view key);
  std::optional<YamlNode> find(std::string_view key);
  YamlNode required(std::string_view key);  //!< refuses a missing key

  double number(std::string_view key, const Bounds& bounds, std::string_view unit);
  double number_or(std::string_view key, double fallback, const Bounds& bounds, std::string_view unit);
  std::optional<double> optional_number(std::string_view key, const Bounds& bounds, std::string_view unit);
  long long integer_or(std::string_view key, long long fallback, const Bounds& bounds, std::string_view unit);
  bool boolean(std::string_view key);
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, const std::string& fallback);
  std::optional<std::string> optional_string(std::string_view key);
  std::array<double, 3> vector3(std::string_view key, const Bounds& bounds, std::string_view unit);
  std::vector<YamlNode> list(std::string_view key);
  template <class E>
  E choice_or(std::string_view key, E fallback, std::initializer_list<Choice<E>> choices);

  //! A map whose keys are names chosen by the file (e.g. materials): every entry, in file
  //! order, all accepted.
  struct Entry {
    std::string key;
    YamlNode key_node;
    YamlNode value;
  };
  std::vector<Entry> entries();

  //! Refuses the first key that was not asked for, suggesting an accepted one spelled alike.
  void finish() const;

  //! Throws a YamlError at the value of `key`; when the key is absent (a check failing on a
  //! default), at this map, with the key's path and "(default)" added to the message.
  [[noreturn]] void fail(std::string_view key, const std::string& message);

 private:
  //! "missing required key; expected <wanted>", naming a present key spelled alike.
  [[noreturn]] void fail_missing(std::string_view key, const std::string& wanted) const;

  YamlNode node_;
  std::vector<Entry> entries_;
  std::vector<std::string> asked_;
};

template <class E>
E YamlNode::as_choice(std::initializer_list<Choice<E>> choices) const {
  std::vector<std::string_view> names;
  for (const Choice<E>& c : choices) names.push_back(c.name);
  return (choices.begin() + static_cast<std::ptrdiff_t>(as_choice_index(names)))->value;
}

template <class E>
E YamlMap::choice_or(std::string_view key, E fallback, std::initializer_list<Choice<E>> choices) {
  const std::optional<YamlNode> n = find(key);
  return n ? n->as_choice(choices) : fallback;
}

}  // namespace tecs::core
