#include "tecs/analysis/run_kind.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace tecs::analysis {

namespace {
std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g m", v);
  return b;
}
}  // namespace

RunClassification classify_run(const RunData& run, const std::string& station, const std::string& elevator) {
  RunClassification c;
  std::string what;
  if (run.has("crawler.travel")) {
    const auto& travel = run.column("crawler.travel", "m");
    const auto [lo, hi] = std::minmax_element(travel.begin(), travel.end());
    c.travel_range_m = *hi - *lo;
    what = "the crawler's travel (crawler.travel[m]) spans ";
  } else {
    std::array<const std::vector<double>*, 6> xyz{};
    for (std::size_t a = 0; a < 3; ++a) {
      const char* axis = std::array{".cmrf_x", ".cmrf_y", ".cmrf_z"}[a];
      xyz[a] = &run.column(elevator + axis, "m");
      xyz[a + 3] = &run.column(station + axis, "m");
    }
    double lo = 0.0, hi = 0.0;
    for (std::size_t i = 0; i < run.rows(); ++i) {
      const double d = std::hypot((*xyz[0])[i] - (*xyz[3])[i], (*xyz[1])[i] - (*xyz[4])[i], (*xyz[2])[i] - (*xyz[5])[i]);
      lo = i == 0 ? d : std::min(lo, d);
      hi = i == 0 ? d : std::max(hi, d);
    }
    c.travel_range_m = hi - lo;
    what = "no crawler.travel column; the Station-elevator distance spans ";
  }
  c.kind = c.travel_range_m > kManeuverTravelRange_m ? RunKind::maneuver : RunKind::station_keeping;
  c.reason = what + metres(c.travel_range_m) + (c.kind == RunKind::maneuver ? " > " : " <= ") + metres(kManeuverTravelRange_m) + ": " +
             (c.kind == RunKind::maneuver ? "a maneuver (Figs. 6-7)" : "station keeping (Figs. 4-5)");
  return c;
}

const char* to_string(RunKind kind) { return kind == RunKind::maneuver ? "maneuver" : "station keeping"; }

}  // namespace tecs::analysis
