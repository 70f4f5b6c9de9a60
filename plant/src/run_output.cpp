#include "tecs/plant/run_output.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <system_error>

#include "tecs/core/constants.hpp"
#include "tecs/core/text_file.hpp"

namespace tecs::plant {

std::vector<std::string> timeseries_columns(const core::Scenario& sc) {
  std::vector<std::string> c = {"time[s]", "tick", "cm.altitude[m]", "cm.illumination[-]", "libration.theta[rad]", "libration.phi[rad]"};
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    const std::string& b = sc.bodies[i].name;
    for (const char* axis : {"x", "y", "z"}) c.push_back(b + ".cmrf_" + axis + "[m]");
    for (const char* axis : {"front", "side", "long"}) c.push_back(b + ".sf_" + axis + "[m/s^2]");
    if (i > 0 && i + 1 < sc.bodies.size()) {
      c.push_back(b + ".lateral_in_plane[m]");
      c.push_back(b + ".lateral_out_of_plane[m]");
    }
  }
  for (const auto& s : sc.segments) {
    c.push_back(s.name + ".length[m]");
    c.push_back(s.name + ".deployed_length[m]");
    c.push_back(s.name + ".natural_length[m]");
    c.push_back(s.name + ".tension[N]");
    c.push_back(s.name + ".temperature[K]");
    c.push_back(s.name + ".reel_rate[m/s]");
  }
  c.emplace_back("crawler.travel[m]");
  c.emplace_back("crawler.rate[m/s]");
  return c;
}

std::vector<double> timeseries_row(const Measurements& m) {
  std::vector<double> r = {static_cast<double>(m.time_ns) / static_cast<double>(core::kNanosecondsPerSecond),
                           static_cast<double>(m.tick),
                           m.center_of_mass_altitude_m,
                           m.illumination_fraction,
                           m.geometry.libration_in_plane_rad,
                           m.geometry.libration_out_of_plane_rad};
  const std::size_t n = m.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& b = m.bodies[i];
    for (int k = 0; k < 3; ++k) r.push_back(b.position_cmrf_m[k]);
    for (int k = 0; k < 3; ++k) r.push_back(b.specific_force_sbrf_m_per_s2[k]);
    if (i > 0 && i + 1 < n) {
      r.push_back(m.geometry.lateral_in_plane_m[i]);
      r.push_back(m.geometry.lateral_out_of_plane_m[i]);
    }
  }
  for (const auto& s : m.segments) {
    r.insert(r.end(), {s.length_m, s.deployed_length_m, s.natural_length_m, s.tension_N, s.temperature_K, s.reel_rate_m_per_s});
  }
  r.push_back(m.crawler_travel_m);
  r.push_back(m.crawler_rate_m_per_s);
  return r;
}

RunOutput::RunOutput(const std::filesystem::path& dir, const core::Scenario& scenario)
    : dir_(dir), scenario_(scenario), columns_(timeseries_columns(scenario)), extremes_(columns_.size()) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create output folder " + dir_.string() + ": " + ec.message());
  const auto path = dir_ / "timeseries.csv";
  csv_.open(path);
  if (!csv_) throw std::runtime_error("cannot write " + path.string() + ": " + std::generic_category().message(errno));
  for (std::size_t i = 0; i < columns_.size(); ++i) csv_ << (i ? "," : "") << columns_[i];
  csv_ << '\n' << std::setprecision(std::numeric_limits<double>::max_digits10);
  csv_.flush();
  if (!csv_) throw std::runtime_error("cannot write " + path.string() + ": " + std::generic_category().message(errno));
  complete_bytes_ = static_cast<std::uint64_t>(csv_.tellp());
}

void RunOutput::write(const Measurements& m) {
  const std::vector<double> row = timeseries_row(m);
  for (std::size_t i = 0; i < row.size(); ++i) {
    csv_ << (i ? "," : "") << row[i];
    auto& e = extremes_[i];
    if (rows_ == 0) e.min = e.max = row[i];
    e.min = std::min(e.min, row[i]);
    e.max = std::max(e.max, row[i]);
  }
  csv_ << '\n';
  csv_.flush();
  if (!csv_) cut_at_last_row(m.tick, std::generic_category().message(errno));
  complete_bytes_ = static_cast<std::uint64_t>(csv_.tellp());
  for (const auto& s : m.segments) {
    if (s.tension_N == 0.0) ++slack_samples_;
  }
  ++rows_;
}

// A row that could not be written whole (a full disk): the file is cut back to its last whole
// row, so that it stays a valid CSV, and the error names the file and the tick.
void RunOutput::cut_at_last_row(std::int64_t tick, const std::string& reason) {
  const auto path = dir_ / "timeseries.csv";
  csv_.close();
  std::error_code ec;
  std::filesystem::resize_file(path, complete_bytes_, ec);
  write_error_ = path.string() + ": cannot write the row of tick " + std::to_string(tick) + ": " + reason +
                 (ec ? " (and cannot cut it back to its last whole row: " + ec.message() + ")" : " (cut back to its last whole row)");
  throw std::runtime_error(*write_error_);
}

void RunOutput::finish(const Measurements& last, const IntegratorStats& stats, const RadialEquilibrium& eq, double wall_s,
                       const std::string& status, const nlohmann::json* extra) {
  using nlohmann::json;
  const double sim_s = static_cast<double>(last.time_ns) / static_cast<double>(core::kNanosecondsPerSecond);
  json j;
  j["scenario"] = {{"name", scenario_.name}, {"file", scenario_.source_file}, {"description", scenario_.description}};
  j["status"] = status;
  j["sim_time_s"] = sim_s;
  j["ticks"] = last.tick;
  j["rows"] = rows_;
  j["wall_time_s"] = wall_s;
  j["speed_x_real_time"] = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  j["integrator"] = {{"accepted_steps", stats.accepted_steps},
                     {"rejected_steps", stats.rejected_steps},
                     {"derivative_evaluations", stats.derivative_evaluations}};
  json init;
  init["rate_rad_per_s"] = eq.rate_rad_per_s;
  init["iterations"] = eq.iterations;
  for (std::size_t i = 0; i < scenario_.bodies.size(); ++i) init["offset_from_cm_m"][scenario_.bodies[i].name] = eq.offsets_m[i];
  for (std::size_t k = 0; k < scenario_.segments.size(); ++k) {
    init["segments"][scenario_.segments[k].name] = {
        {"stretched_length_m", eq.stretched_length_m[k]}, {"deployed_length_m", eq.deployed_length_m[k]}, {"tension_N", eq.tension_N[k]}};
  }
  j["initial_equilibrium"] = init;
  json ext = json::object();
  for (std::size_t i = 0; i < columns_.size(); ++i) ext[columns_[i]] = {{"min", extremes_[i].min}, {"max", extremes_[i].max}};
  j["extremes"] = ext;
  j["slack_segment_samples"] = slack_samples_;
  j["terminator_events"] = json::array();
  for (const TerminatorEvent& e : last.terminator_events) {
    j["terminator_events"].push_back({{"time_s", e.time_s}, {"crossing", std::string(to_string(e.crossing))}});
  }
  if (extra) j.update(*extra);
  core::write_text_file_atomically(dir_ / "summary.json", j.dump(2) + "\n");  // whole or not at all
}

}  // namespace tecs::plant
