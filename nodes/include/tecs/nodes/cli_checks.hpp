#pragma once
// The checks of option values that every command and node share, each refusing a value with
// the value and what is allowed in plain words (CLI11's own numeric checks print the range as
// "0.000000 to 1797693134862315708...", about 300 digits).

#include <CLI/CLI.hpp>

namespace tecs::nodes {

//! --domain: Cyclone DDS's domain ids, 0-232 (its default port mapping ends there).
CLI::Validator domain_id_check();
//! A number > 0 ("must be > 0, got 0").
CLI::Validator positive_number();
//! A number >= 0.
CLI::Validator non_negative_number();

}  // namespace tecs::nodes
