#include "tecs/nodes/cli_checks.hpp"

#include <charconv>
#include <optional>
#include <string>
#include <system_error>

namespace tecs::nodes {

namespace {

std::optional<double> number(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<long> whole_number(const std::string& text) {
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

CLI::Validator domain_id_check() {
  return {[](std::string& value) -> std::string {
            const auto id = whole_number(value);
            return id && *id >= 0 && *id <= 232 ? std::string() : "DDS domain id " + value + ": Cyclone DDS takes 0-232";
          },
          "0-232"};
}

CLI::Validator positive_number() {
  return {[](std::string& value) -> std::string {
            const auto v = number(value);
            return v && *v > 0.0 ? std::string() : "must be a number > 0, got " + value;
          },
          "> 0"};
}

CLI::Validator non_negative_number() {
  return {[](std::string& value) -> std::string {
            const auto v = number(value);
            return v && *v >= 0.0 ? std::string() : "must be a number >= 0, got " + value;
          },
          ">= 0"};
}

}  // namespace tecs::nodes
