#include "tecs/sweep/sweep_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include "tecs/core/text_file.hpp"
#include "tecs/core/yaml_reader.hpp"
#include "tecs/sweep/key_path.hpp"
#include "tecs/sweep/sweep_sampling.hpp"

namespace tecs::sweep {

namespace fs = std::filesystem;
using core::Bounds;
using core::YamlError;
using core::YamlMap;
using core::YamlNode;

namespace {
Place place_of(const YamlNode& n) { return {n.file(), n.line(), n.column(), n.path()}; }

//! The grid points of a range: count points, or from + i step up to `to` (within 1e-9 of a step).
std::vector<double> grid_points(const Range& r, const YamlNode& where) {
  std::vector<double> points;
  if (r.count) {
    const long long n = *r.count;
    for (long long i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
      points.push_back(r.log ? r.from * std::pow(r.to / r.from, f) : r.from + f * (r.to - r.from));
    }
    if (n > 1) points.back() = r.to;  // exactly the end written
    return points;
  }
  const double steps = (r.log ? std::log(r.to / r.from) / std::log(*r.step) : (r.to - r.from) / *r.step);
  if (steps < 0.0) where.fail("step " + number_text(*r.step) + " does not lead from " + number_text(r.from) + " to " + number_text(r.to));
  if (steps + 1.0 > static_cast<double>(kMaxCases)) where.fail("more than " + std::to_string(kMaxCases) + " points");
  const auto n = static_cast<long long>(std::floor(steps + 1e-9)) + 1;
  for (long long i = 0; i < n; ++i) {
    points.push_back(r.log ? r.from * std::pow(*r.step, static_cast<double>(i)) : r.from + static_cast<double>(i) * *r.step);
  }
  return points;
}

Range read_range(const YamlNode& node, SweepMode mode) {
  YamlMap m = node.as_map();
  Range r;
  r.place = place_of(node);
  r.from = m.number("from", Bounds::any(), "");
  r.to = m.number("to", Bounds::any(), "");
  r.log = m.boolean_or("log", false);
  if (m.has("count")) r.count = m.integer_or("count", 0, Bounds::closed(1, static_cast<double>(kMaxCases)), "");
  if (m.has("step")) r.step = m.number("step", r.log ? Bounds::open(1.0, HUGE_VAL) : Bounds::any(), "");
  m.finish();
  if (r.log && (r.from <= 0.0 || r.to <= 0.0)) m.fail("log", "a log range needs from and to > 0");
  if (mode == SweepMode::random) {
    if (r.count || r.step) m.fail(r.count ? "count" : "step", "a random sample draws from the range: no count or step");
    if (!(r.from < r.to)) m.fail("to", "must be > from (" + number_text(r.from) + ") in a random sample");
    return r;
  }
  if (r.count.has_value() == r.step.has_value()) m.fail(r.count ? "step" : "count", "a grid range takes exactly one of count and step");
  if (r.step && *r.step == 0.0) m.fail("step", "must not be 0");
  return r;
}

Axis read_axis(const YamlNode& node, SweepMode mode) {
  YamlMap m = node.as_map();
  Axis axis;
  const YamlNode key = m.required("key");
  axis.key = key.as_string();
  axis.key_place = place_of(key);
  try {
    parse_key_path(axis.key);
  } catch (const std::invalid_argument& e) {
    key.fail(e.what());
  }
  const auto values = m.find("values");
  const auto range = m.find("range");
  if (values.has_value() == range.has_value()) m.fail(values ? "range" : "values", "an axis takes exactly one of values and range");
  if (values) {
    const std::vector<YamlNode> list = values->as_list();
    if (list.empty()) values->fail("an axis needs at least one value");
    for (const YamlNode& v : list) {
      if (!v.is_scalar()) v.fail("a value must be a single number or name, got " + v.kind());
      axis.values.push_back(v.as_string());
      axis.value_places.push_back(place_of(v));
    }
  } else {
    Range r = read_range(*range, mode);
    if (mode == SweepMode::grid) {
      for (double x : grid_points(r, *range)) {
        axis.values.push_back(number_text(x));
        axis.value_places.push_back(r.place);
      }
    } else {
      axis.range = r;
    }
  }
  m.finish();
  return axis;
}
}  // namespace

std::string number_text(double x) {
  char b[32];
  const auto [end, error] = std::to_chars(b, b + sizeof b, x);
  return error == std::errc() ? std::string(b, end) : std::to_string(x);
}

SweepFile parse_sweep_file(const std::string& text, const std::string& source_name, const std::string& folder) {
  const YamlNode doc = YamlNode::parse(text, source_name);
  YamlMap m = doc.as_map();
  SweepFile s;
  s.path = source_name;
  s.name = m.string_or("name", fs::path(source_name).stem().string());
  s.description = m.string_or("description", "");
  const YamlNode base = m.required("base");
  s.base_place = place_of(base);
  const fs::path base_path = base.as_string();
  s.base_scenario = (base_path.is_absolute() ? base_path : fs::path(folder) / base_path).lexically_normal().string();
  if (!fs::is_regular_file(s.base_scenario)) base.fail("no scenario file " + s.base_scenario);
  s.mode = m.choice_or<SweepMode>("mode", SweepMode::grid, {{"grid", SweepMode::grid}, {"random", SweepMode::random}});
  if (s.mode == SweepMode::random) {
    s.samples = static_cast<std::size_t>(m.integer_or("samples", 0, Bounds::closed(1, static_cast<double>(kMaxCases)), ""));
    if (!m.has("samples")) m.required("samples");
    s.seed = static_cast<std::uint64_t>(m.integer_or("seed", 0, Bounds::non_negative(), ""));
    if (!m.has("seed")) m.required("seed");  // a sample nobody can draw again is refused
  } else {
    for (const char* k : {"samples", "seed"}) {
      if (m.has(k)) m.fail(k, "only a random sample (mode: random) takes " + std::string(k));
    }
  }
  const YamlNode axes = m.required("axes");
  const std::vector<YamlNode> list = axes.as_list();
  if (list.empty()) axes.fail("a sweep needs at least one axis");
  std::set<std::string> keys;
  for (const YamlNode& a : list) {
    s.axes.push_back(read_axis(a, s.mode));
    if (!keys.insert(s.axes.back().key).second) a.fail("key " + s.axes.back().key + " is swept twice");
  }
  m.finish();
  if (s.mode == SweepMode::grid) {
    double product = 1.0;
    for (const Axis& a : s.axes) product *= static_cast<double>(a.values.size());
    if (product > static_cast<double>(kMaxCases)) {
      axes.fail("the grid has " + number_text(product) + " cases, more than " + std::to_string(kMaxCases));
    }
  }
  return s;
}

SweepFile load_sweep_file(const std::string& path) {
  std::string text;
  try {
    text = core::read_text_file(path);
  } catch (const core::FileError& e) {
    throw YamlError(path, 0, 0, "", e.what());
  }
  return parse_sweep_file(text, path, fs::path(path).parent_path().string());
}

std::size_t case_count(const SweepFile& s) {
  if (s.mode == SweepMode::random) return s.samples;
  std::size_t n = 1;
  for (const Axis& a : s.axes) n *= a.values.size();
  return n;
}

std::vector<SweepCase> expand_cases(const SweepFile& s) {
  const std::size_t n = case_count(s);
  std::vector<SweepCase> cases(n);
  for (std::size_t i = 0; i < n; ++i) {
    cases[i].index = i;
    std::vector<std::size_t> digit(s.axes.size());  // grid: i in mixed radix, the last axis fastest
    std::size_t rest = i;
    for (std::size_t a = s.axes.size(); a-- > 0 && s.mode == SweepMode::grid;) {
      digit[a] = rest % s.axes[a].values.size();
      rest /= s.axes[a].values.size();
    }
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      const Axis& axis = s.axes[a];
      std::string value;
      if (s.mode == SweepMode::grid) {
        value = axis.values[digit[a]];
      } else {
        const double u = unit_draw(s.seed, i, a);
        if (axis.range) {
          const Range& r = *axis.range;
          value = number_text(r.log ? r.from * std::pow(r.to / r.from, u) : r.from + u * (r.to - r.from));
        } else {
          value = axis.values[std::min(axis.values.size() - 1, static_cast<std::size_t>(u * static_cast<double>(axis.values.size())))];
        }
      }
      cases[i].settings.push_back({axis.key, value});
    }
  }
  return cases;
}

}  // namespace tecs::sweep
