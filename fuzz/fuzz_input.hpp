#pragma once
// What every fuzz target needs: the input as text, and the rule that a parser's own error is
// the only exception allowed out (anything else escapes to libFuzzer and is a finding).
#include <cstddef>
#include <cstdint>
#include <string>

namespace tecs::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

}  // namespace tecs::fuzz
