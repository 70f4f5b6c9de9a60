#include "tecs/nodes/crawler_node.hpp"

#include <filesystem>

#include "tecs/controllers/control_error.hpp"
#include "tecs/core/node_names.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::nodes {

CrawlerLaw::CrawlerLaw(const core::Scenario& scenario, std::string state_file, const dds::Domain& domain)
    : planner_(controllers::make_crawler_planner("mht")),
      period_ns_(core::control_timing(scenario.simulation).control_period_ns),
      state_file_(std::move(state_file)),
      spec_{std::string(core::names::kCrawler), false, 0},
      guidance_writer_(domain),
      requests_(domain),
      output_(guidance_writer_) {
  planner_->configure(scenario);
  if (!state_file_.empty() && std::filesystem::exists(state_file_)) {
    planner_->restore_plan(core::read_text_file(state_file_));
    exec::log::warn("resumed from {}", state_file_);
  }
  save_state();
  guidance_.reel_feedforward_m_per_s.assign(scenario.segments.size(), 0.0);
  last_safe_ = guidance_;
}

// The plan, written whole and atomically (a new file renamed over the old), so that a planner
// started again mid-run flies on where the one before was. Not real-time safe: only when the
// plan changes (a maneuver started or arrived, a request).
void CrawlerLaw::save_state() {
  saved_version_ = planner_->plan_version();
  if (!state_file_.empty()) core::write_text_file_atomically(state_file_, planner_->plan_state());
}

void CrawlerLaw::activate(const core::SensorFrame& frame) {
  if (!planner_->active()) planner_->activate(frame);
}

CycleResult CrawlerLaw::cycle(const core::SensorFrame& f, const core::Guidance*) {
  try {
    planner_->update(f.time_ns, period_ns_, f, guidance_);
  } catch (const controllers::ControlError& e) {
    return CycleResult::refusal(e.what());
  }
  guidance_writer_.write(guidance_, guidance_.tick * period_ns_);
  last_safe_ = guidance_;
  if (planner_->plan_version() != saved_version_) save_state();  // kept before anything else can happen
  return CycleResult::computed();
}

void CrawlerLaw::hold(std::int64_t tick, std::int64_t) {
  last_safe_.tick = tick + 1;
  last_safe_.planned_from_tick = tick;
  guidance_writer_.write(last_safe_, last_safe_.tick * period_ns_);
}

void CrawlerLaw::idle() {
  requests_.take([&](const dds::ManeuverRequestSample& r) {
    try {
      if (!r.maneuver) throw std::invalid_argument(r.refusal);
      planner_->request(*r.maneuver);
      save_state();
      exec::log::info("maneuver request {} accepted", r.request_id);
    } catch (const std::exception& e) {
      exec::log::error("maneuver request {} refused: {}", r.request_id, e.what());
    }
  });
}

}  // namespace tecs::nodes
