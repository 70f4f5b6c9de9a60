#pragma once
// `tecs analyze FILE.mcap`: a recording as the analysis's RunData, the same columns an output
// folder's timeseries.csv has (time, tick; per body cmrf_x/y/z [m], sf_front/side/long
// [m/s^2]; per segment length, deployed_length [m], tension [N], temperature [K], reel_rate
// [m/s]; crawler.travel [m], crawler.rate [m/s]), at the scenario's output interval, from the
// recorded tecs/SensorFrame and tecs/Scenario (decoded by the schemas the file stores).
// Positions: the frame's are relative to the Station; the CMRF ones are relative to the bodies'
// centre of mass (the scenario's masses; with beaded tethers the beads' mass is left out, said
// in a note). A decimated recording (--record-every N) gives rows every lcm(N, ticks per
// output) ticks, said in a note.

#include "tecs/analysis/run_data.hpp"

namespace tecs::apps {

class McapRunReader final : public analysis::RunReader {
 public:
  std::string kind() const override { return "MCAP recording (FILE.mcap of tecs launch or tecs record)"; }
  bool accepts(const std::filesystem::path& path) const override;
  analysis::RunData read(const std::filesystem::path& path, const std::optional<std::filesystem::path>& scenario_file) const override;
};

}  // namespace tecs::apps
