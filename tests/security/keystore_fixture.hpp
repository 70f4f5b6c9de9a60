#pragma once
// Keystores made for a test in its own temporary folder (keys are never committed), and the
// ways a test spoils one.

#include <filesystem>
#include <string>

#include "tecs/security/keystore.hpp"
#include "tecs/security/keystore_layout.hpp"
#include "tree_paths.hpp"

namespace tecs::testing {

namespace fs = std::filesystem;

//! A fresh keystore at BUILD/test_output/NAME with every TECS node (valid now).
inline security::KeystoreLayout fresh_keystore(const std::string& name) {
  const fs::path dir = tecs::testing::binary_dir() / "test_output" / name;
  fs::remove_all(dir);
  security::init_keystore(dir, security::Validity{});
  return security::KeystoreLayout{dir};
}

//! Seconds since the epoch of a UTC date at midnight ("2020-01-01").
inline std::int64_t utc_midnight(int year, int month, int day) {
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  return static_cast<std::int64_t>(timegm(&tm));
}

}  // namespace tecs::testing
