#pragma once
// What one case of a sweep gives: its inputs, whether it ran, and the crawl's figures of merit.
// The figures are those of `tecs analyze` (tecs::analysis, metrics.hpp) computed on the run's
// samples, so a case's row equals the analysis of the same scenario run alone by `tecs run`.
//
//   crawl_start_s, crawl_end_s  the crawl's first and last sample (analysis::kCrawlStartFraction,
//                               kCrawlEndFraction of the peak crawler rate) [s]
//   crawl_time_s                their difference [s]
//   crawl_ended                 whether the crawler's rate had fallen below that 1 % before the
//                               run's last sample (false: the run stops mid-crawl; lengthen
//                               simulation.duration_s)
//   final_distance_m            Station–elevator distance at the end [m]
//   final_distance_error_m      final distance − the maneuver's target distance [m] (signed;
//                               absent for a g-level target)
//   final_g_level_error         the elevator's final longitudinal level − a g-level target [g]
//   peak_crawl_speed_m_per_s    max |crawler rate| [m/s]
//   station_peak_{front,side,long}_g  max |a| of the Station's accelerometer per SBRF axis over
//                               the run [g] (the 1e-5 g requirement is on these)
//   station_peak_g              max over the run of |a| of the Station [g]
//   reel_rate_limited_ticks, reel_acceleration_limited_ticks   ticks a reel's command exceeded
//                               its rate limit / a reel's acceleration limit kept it from its
//                               command, summed over the reels
//   crawler_rate_limited_ticks, crawler_acceleration_limited_ticks   the same for the crawler
//   wall_time_s                 the case's wall-clock time [s]

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tecs/sweep/sweep_file.hpp"

namespace tecs::sweep {

struct CaseResult {
  std::size_t index = 0;
  std::vector<Setting> settings;
  std::string status;  //!< "completed", "failed: WHY" (the run stopped), "refused: WHY" (the scenario)
  std::optional<double> crawl_start_s, crawl_end_s, crawl_time_s;
  bool crawl_ended = false;
  std::optional<double> final_distance_m, final_distance_error_m, final_g_level_error;
  std::optional<double> peak_crawl_speed_m_per_s;
  std::optional<double> station_peak_front_g, station_peak_side_g, station_peak_long_g, station_peak_g;
  std::int64_t reel_rate_limited_ticks = 0, reel_acceleration_limited_ticks = 0;
  std::int64_t crawler_rate_limited_ticks = 0, crawler_acceleration_limited_ticks = 0;
  double sim_time_s = 0.0;  //!< how far the run got [s]
  double wall_time_s = 0.0;

  bool completed() const { return status == "completed"; }
};

//! The output columns after the inputs, in order (results.csv's header after the swept keys).
const std::vector<std::string>& result_columns();
//! The value of result column `name` as CSV text ("" when absent).
std::string result_cell(const CaseResult& r, const std::string& name);

nlohmann::json to_json(const CaseResult& r);
//! Throws std::runtime_error naming `source` and the field when `j` is not a case result.
CaseResult case_result_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace tecs::sweep
