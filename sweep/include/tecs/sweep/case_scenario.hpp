#pragma once
// The scenario of a case: the base scenario's YAML with the case's settings written in, read by
// the scenario loader like any file. Before a sweep runs, every value of every axis is tried
// alone on the base (check_axes): a value the loader refuses is the sweep file's error, at the
// value's line. A combination the loader refuses is that case's error only (a row "refused").

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tecs/core/scenario.hpp"
#include "tecs/sweep/sweep_file.hpp"

namespace tecs::sweep {

//! A setting that cannot be written into the base scenario, or that the loader refuses.
class SettingError : public std::runtime_error {
 public:
  //! key_fault: the key is wrong (the base cannot take it, or the loader does not know it),
  //! whatever the value.
  SettingError(const std::string& message, bool key_fault) : std::runtime_error(message), key_fault_(key_fault) {}
  bool key_fault() const noexcept { return key_fault_; }

 private:
  bool key_fault_;
};

class BaseScenario {
 public:
  //! Reads the base scenario file and checks it loads as it is (throws core::ScenarioError).
  explicit BaseScenario(const std::string& path);
  ~BaseScenario();
  BaseScenario(BaseScenario&&) noexcept;

  const std::string& path() const { return path_; }
  //! The case's scenario as YAML text: the base with `settings` written in. A map key that is
  //! absent is added; a list element must exist. Throws SettingError naming the key.
  std::string case_yaml(const std::vector<Setting>& settings, const std::string& header_comment) const;
  //! The case's scenario, read from case_yaml(); `source_name` stands for the file. Throws
  //! SettingError with the loader's message (the key and what it accepts).
  core::Scenario case_scenario(const std::vector<Setting>& settings, const std::string& source_name) const;
  //! The same from case_yaml()'s text, already made (the sweep writes it to the case's file).
  static core::Scenario read_case(const std::string& case_yaml, const std::string& source_name);

 private:
  struct Document;
  std::string path_;
  std::unique_ptr<Document> document_;
};

//! Tries every value of every axis alone on the base (for a random range, both ends): the
//! loader reads it and the closed loop is made from it (which checks what the loader leaves to
//! the controllers, e.g. their names). Throws core::YamlError at the sweep file's value (or key,
//! for a key the base cannot take) with the reason.
void check_axes(const SweepFile& sweep, const BaseScenario& base);

}  // namespace tecs::sweep
