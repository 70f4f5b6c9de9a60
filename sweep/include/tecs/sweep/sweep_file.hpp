#pragma once
// A sweep file: a base scenario and the axes along which its keys vary (docs/sweeps.md).
//
//     name: mht_alpha_gamma
//     base: ../crawl_1km_to_5km.yaml          # relative to this file
//     mode: grid                              # or random (then samples: N, seed: S)
//     axes:
//       - key: maneuver.alpha_per_s
//         values: [5.0e-4, 1.0e-3]
//       - key: maneuver.gamma
//         range: {from: 2, to: 6, count: 3}   # or step: 2; log: true for a geometric series
//
// A grid is every combination, the first axis varying slowest. A random sample draws each axis
// of each case independently (a listed value uniformly, a range uniformly or log-uniformly)
// from a generator seeded by (seed, case, axis): case i is the same whatever the sample size,
// so a larger sample of the same seed extends a smaller one. Everything wrong is refused with
// the file, line, column and key (tecs::core::YamlError).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tecs::sweep {

//! Where a value of the sweep file is, for messages that must point at it.
struct Place {
  std::string file;
  int line = 0;     //!< 1-based
  int column = 0;   //!< 1-based
  std::string key;  //!< key path in the sweep file, e.g. axes[1].values[0]
};

//! A number range of an axis. Grid: count points (or from, from + step, ... up to `to`); random:
//! drawn in [from, to].
struct Range {
  double from = 0.0, to = 0.0;
  std::optional<long long> count;
  std::optional<double> step;
  bool log = false;  //!< geometric (grid) or log-uniform (random); needs from, to > 0
  Place place;
};

struct Axis {
  std::string key;  //!< the scenario key, as written: maneuver.alpha_per_s, bodies[elevator].mass_kg
  Place key_place;
  std::vector<std::string> values;  //!< listed values, as written; a grid range's points
  std::vector<Place> value_places;  //!< one per value (a range's points: the range's place)
  std::optional<Range> range;       //!< random mode's range (grid ranges are expanded into values)
};

enum class SweepMode { grid, random };

struct SweepFile {
  std::string path;  //!< as given
  std::string name;  //!< `name`, else the file's stem
  std::string description;
  std::string base_scenario;  //!< the base scenario's path, resolved against the sweep file's folder
  Place base_place;
  SweepMode mode = SweepMode::grid;
  std::uint64_t seed = 0;   //!< random mode
  std::size_t samples = 0;  //!< random mode
  std::vector<Axis> axes;
};

//! One axis's value in a case.
struct Setting {
  std::string key;
  std::string value;  //!< YAML scalar text
  bool operator==(const Setting&) const = default;
};

struct SweepCase {
  std::size_t index = 0;
  std::vector<Setting> settings;  //!< one per axis, in axis order
};

//! Largest number of cases a sweep may have (a grid's product or a sample): 1e6.
inline constexpr std::size_t kMaxCases = 1'000'000;

//! Reads and checks a sweep file. Throws tecs::core::YamlError.
SweepFile load_sweep_file(const std::string& path);
//! Parses sweep YAML text; `source_name` stands for the file, `folder` is where `base` is relative to.
SweepFile parse_sweep_file(const std::string& text, const std::string& source_name, const std::string& folder);

//! Number of cases without making them.
std::size_t case_count(const SweepFile& sweep);
//! The cases, index order.
std::vector<SweepCase> expand_cases(const SweepFile& sweep);

//! A number as a scenario value: the shortest text that reads back to the same double.
std::string number_text(double x);

}  // namespace tecs::sweep
