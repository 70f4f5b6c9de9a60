#include "tecs/sweep/key_path.hpp"

#include <cctype>
#include <charconv>

namespace tecs::sweep {

namespace {
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

[[noreturn]] void refuse(const std::string& key, std::size_t at, const std::string& what) {
  throw std::invalid_argument("key '" + key + "': " + what + " at character " + std::to_string(at + 1) +
                              " (a key reads like maneuver.alpha_per_s or bodies[elevator].mass_kg)");
}

//! The selector between [ and ] at `at` (the '['); returns the position after the ']'.
std::size_t read_selector(const std::string& key, std::size_t at, KeyStep& step) {
  const std::size_t close = key.find(']', at);
  if (close == std::string::npos) refuse(key, at, "'[' without ']'");
  const std::string inside = key.substr(at + 1, close - at - 1);
  if (inside.empty()) refuse(key, at, "an empty [ ]");
  for (char c : inside) {
    if (!name_char(c)) refuse(key, at, "a list element is chosen by its index or name, not '" + inside + "'");
  }
  std::size_t index = 0;
  const auto [end, error] = std::from_chars(inside.data(), inside.data() + inside.size(), index);
  if (error == std::errc() && end == inside.data() + inside.size()) {
    step.index = index;
  } else {
    step.element = inside;
  }
  return close + 1;
}
}  // namespace

std::vector<KeyStep> parse_key_path(const std::string& key) {
  std::vector<KeyStep> steps;
  std::size_t at = 0;
  while (true) {
    KeyStep step;
    const std::size_t start = at;
    while (at < key.size() && name_char(key[at])) ++at;
    if (at == start) refuse(key, at, at < key.size() ? std::string("unexpected '") + key[at] + "'" : "a name missing");
    step.name = key.substr(start, at - start);
    if (at < key.size() && key[at] == '[') at = read_selector(key, at, step);
    steps.push_back(std::move(step));
    if (at == key.size()) return steps;
    if (key[at] != '.') refuse(key, at, std::string("unexpected '") + key[at] + "'");
    ++at;
  }
}

}  // namespace tecs::sweep
