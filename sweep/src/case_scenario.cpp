#include "tecs/sweep/case_scenario.hpp"

#include <yaml-cpp/yaml.h>

#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/loop/closed_loop.hpp"
#include "tecs/sweep/key_path.hpp"

namespace tecs::sweep {

struct BaseScenario::Document {
  YAML::Node root;
};

namespace {
//! The list element `step` selects, by index or by its name.
YAML::Node element_of(YAML::Node list, const KeyStep& step, const std::string& where) {
  if (!list.IsSequence()) throw SettingError(where + " is not a list in the base scenario", true);
  if (step.index) {
    if (*step.index >= list.size()) {
      throw SettingError(where + "[" + std::to_string(*step.index) + "]: the base scenario's " + where + " has " +
                             std::to_string(list.size()) + " elements",
                         true);
    }
    return list[*step.index];
  }
  std::string names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const YAML::Node name = item.IsMap() ? item["name"] : YAML::Node();
    if (!name || !name.IsScalar()) continue;
    if (name.Scalar() == *step.element) return list[i];
    names += (names.empty() ? "" : ", ") + name.Scalar();
  }
  throw SettingError(where + "[" + *step.element + "]: no element of " + where + " is named " + *step.element +
                         (names.empty() ? "" : " (there are " + names + ")"),
                     true);
}

void write_setting(const YAML::Node& root, const Setting& s) {
  const std::vector<KeyStep> steps = parse_key_path(s.key);
  YAML::Node node = root;
  std::string where;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const KeyStep& step = steps[i];
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw SettingError(s.key + ": the base scenario's " + (where.empty() ? "document" : where) + " is not a map", true);
    }
    where += (where.empty() ? "" : ".") + step.name;
    YAML::Node child = node[step.name];  // an absent map key is added
    if (step.index || step.element) {
      if (!child.IsDefined() || child.IsNull()) throw SettingError(s.key + ": the base scenario has no list " + where, true);
      child.reset(element_of(child, step, where));  // reset: rebinds (= would overwrite the list)
      where += step.index ? "[" + std::to_string(*step.index) + "]" : "[" + *step.element + "]";
    }
    if (i + 1 == steps.size()) {
      if (child.IsDefined() && (child.IsMap() || child.IsSequence())) {
        throw SettingError(s.key + ": the base scenario's " + where + " is a " + (child.IsMap() ? "map" : "list") + ", not a single value",
                           true);
      }
      child = s.value;
    }
    node.reset(child);
  }
}
}  // namespace

BaseScenario::BaseScenario(const std::string& path) : path_(path), document_(std::make_unique<Document>()) {
  core::load_scenario(path);  // the base itself must be right, with its own lines in the message
  document_->root = YAML::Load(core::read_text_file(path));
}

BaseScenario::~BaseScenario() = default;
BaseScenario::BaseScenario(BaseScenario&&) noexcept = default;

std::string BaseScenario::case_yaml(const std::vector<Setting>& settings, const std::string& header_comment) const {
  YAML::Node root = YAML::Clone(document_->root);
  for (const Setting& s : settings) {
    try {
      write_setting(root, s);
    } catch (const std::invalid_argument& e) {
      throw SettingError(e.what(), true);
    }
  }
  YAML::Emitter out;
  out << root;
  std::string text;
  for (std::size_t start = 0; start < header_comment.size();) {
    const std::size_t end = header_comment.find('\n', start);
    text += "# " + header_comment.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return text + out.c_str() + "\n";
}

core::Scenario BaseScenario::case_scenario(const std::vector<Setting>& settings, const std::string& source_name) const {
  return read_case(case_yaml(settings, ""), source_name);
}

core::Scenario BaseScenario::read_case(const std::string& text, const std::string& source_name) {
  try {
    return core::parse_scenario(text, source_name);
  } catch (const core::ScenarioError& e) {
    const bool unknown_key = e.message().rfind("unknown key", 0) == 0;
    throw SettingError((e.key().empty() ? "" : e.key() + ": ") + e.message(), unknown_key);
  }
}

void check_axes(const SweepFile& sweep, const BaseScenario& base) {
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    const Axis& axis = sweep.axes[a];
    std::vector<std::pair<std::string, Place>> tries;
    for (std::size_t v = 0; v < axis.values.size(); ++v) tries.emplace_back(axis.values[v], axis.value_places[v]);
    if (axis.range) {
      tries.emplace_back(number_text(axis.range->from), axis.range->place);
      tries.emplace_back(number_text(axis.range->to), axis.range->place);
    }
    for (const auto& [value, place] : tries) {
      try {
        const core::Scenario scenario = base.case_scenario({{axis.key, value}}, base.path());
        try {
          loop::ClosedLoop made(scenario);  // what the loader leaves to the controllers (their names, settings)
        } catch (const std::exception& e) {
          throw SettingError(e.what(), false);
        }
      } catch (const SettingError& e) {
        const Place& p = e.key_fault() ? axis.key_place : place;
        throw core::YamlError(p.file, p.line, p.column, p.key, axis.key + " = " + value + " on " + base.path() + ": " + e.what());
      }
    }
  }
}

}  // namespace tecs::sweep
