#include "tecs/sweep/case_run.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

#include "tecs/analysis/accelerations.hpp"
#include "tecs/analysis/ideal_elevator.hpp"
#include "tecs/analysis/metrics.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/engine/run_to_end.hpp"
#include "tecs/loop/closed_loop.hpp"
#include "tecs/plant/run_output.hpp"

namespace tecs::sweep {

namespace {
//! The case's rows, in memory: the plant's measurements appended to the run's columns.
class MemorySink final : public engine::RunSink {
 public:
  explicit MemorySink(analysis::RunData& run) : run_(run) {}
  void row(const plant::Plant& plant) override {
    const std::vector<double> row = plant::timeseries_row(plant.measure());
    for (std::size_t c = 0; c < row.size(); ++c) run_.columns[c].push_back(row[c]);
  }
  void finish(const plant::Plant&, double, const core::RunResult&) override {}

 private:
  analysis::RunData& run_;
};

void count_saturation(const plant::ActuatorSet& actuators, CaseResult& r) {
  for (std::size_t j = 0; j < actuators.segment_count(); ++j) {
    if (const auto& reel = actuators.reel(j)) {
      r.reel_rate_limited_ticks += reel->saturation().rate_limited_ticks;
      r.reel_acceleration_limited_ticks += reel->saturation().acceleration_limited_ticks;
    }
  }
  if (const auto& crawler = actuators.crawler()) {
    r.crawler_rate_limited_ticks = crawler->saturation().rate_limited_ticks;
    r.crawler_acceleration_limited_ticks = crawler->saturation().acceleration_limited_ticks;
  }
}

double peak_abs(const analysis::ComponentAnalysis& c) { return std::max(std::abs(c.min_g), std::abs(c.max_g)); }
}  // namespace

void crawl_figures(const analysis::RunData& run, CaseResult& r) {
  if (!run.scenario) throw analysis::RunDataError(run.source + ": the scenario is not known, so neither are the Station and the elevator");
  const core::Scenario& sc = *run.scenario;
  const auto crawler = sc.crawler_index();
  if (!crawler || !sc.maneuver) throw analysis::RunDataError(run.source + ": scenario " + sc.name + " has no crawler maneuver");
  const std::string station = sc.bodies[core::reference_body_index(sc)].name;
  const std::string elevator = sc.bodies[*crawler].name;
  const analysis::BodyAccelerations st = analysis::body_accelerations(run, station);
  const analysis::BodyAccelerations el = analysis::body_accelerations(run, elevator);
  const analysis::IdealElevator ideal = analysis::ideal_elevator(run, station, elevator);
  const analysis::ManeuverMetrics m = analysis::maneuver_metrics(run, el, ideal);
  r.crawl_start_s = m.start_s;
  r.crawl_end_s = m.end_s;
  r.crawl_time_s = m.end_s - m.start_s;
  r.crawl_ended = m.end_s < run.time_s().back();
  r.final_distance_m = m.final_distance_m;
  if (m.target_distance_m) r.final_distance_error_m = m.final_distance_m - *m.target_distance_m;
  if (sc.maneuver->target_g_level) r.final_g_level_error = m.final_long_g - *sc.maneuver->target_g_level;
  r.peak_crawl_speed_m_per_s = m.peak_controlled_speed_m_per_s;
  r.station_peak_front_g = peak_abs(st.axes[0]);
  r.station_peak_side_g = peak_abs(st.axes[1]);
  r.station_peak_long_g = peak_abs(st.axes[2]);
  r.station_peak_g = st.max_magnitude_g;
}

CaseResult run_case(const core::Scenario& scenario, std::size_t index, const std::vector<Setting>& settings) {
  CaseResult r;
  r.index = index;
  r.settings = settings;
  const auto start = std::chrono::steady_clock::now();
  analysis::RunData run;
  run.source = "case " + std::to_string(index);
  run.scenario_name = scenario.name;
  run.scenario = scenario;
  r.status = "completed";
  MemorySink sink(run);
  std::unique_ptr<loop::ClosedLoop> loop;
  try {
    loop = std::make_unique<loop::ClosedLoop>(scenario, std::nullopt, &sink);
    plant::Plant& plant = loop->plant();
    run.orbital_rate_rad_per_s = plant.initial_equilibrium().rate_rad_per_s;
    run.column_names = plant::timeseries_columns(scenario);
    run.columns.assign(run.column_names.size(), {});
    loop->engine().start();
    r.status = engine::run_to_end(loop->engine(), [&] { loop->step(); }).result.text();
  } catch (const std::exception& e) {
    r.status = std::string("failed: ") + e.what();
  }
  if (loop) {
    r.sim_time_s = loop->plant().time_s();
    count_saturation(loop->plant().actuators(), r);
  }
  run.status = r.status;
  try {
    if (run.rows() >= 2) crawl_figures(run, r);
  } catch (const std::exception& e) {
    if (r.completed()) r.status = std::string("failed: ") + e.what();
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace tecs::sweep
