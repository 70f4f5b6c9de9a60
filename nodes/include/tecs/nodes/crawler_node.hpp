#pragma once
// The crawler planner's law behind the node runtime (tick_law.hpp): the MHT planner, the
// guidance node. From each tick's sensors it plans the next tick and writes its tecs/Guidance
// (planned travel and speed, the crawler's and every reel's feed-forward); maneuvers come from
// the scenario or from tecs/ManeuverRequest, taken between cycles. With a state file (its
// non-volatile memory) the plan is kept across a restart: written whole, atomically, whenever
// it changes, and resumed from when the node starts. tecs-crawler is this and its command line.

#include <cstdint>
#include <memory>
#include <string>

#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/nodes/tick_law.hpp"

namespace tecs::nodes {

class CrawlerLaw final : public TickLaw {
 public:
  //! state_file: empty for none.
  CrawlerLaw(const core::Scenario& scenario, std::string state_file, const dds::Domain& domain);

  const TickNodeSpec& spec() const { return spec_; }
  const NodeOutput& output() const { return output_; }

  bool needs_guidance(std::int64_t) const override { return false; }
  void activate(const core::SensorFrame& frame) override;
  CycleResult cycle(const core::SensorFrame& frame, const core::Guidance* guidance) override;
  void hold(std::int64_t tick, std::int64_t time_ns) override;
  //! Takes the maneuver requests come since the last cycle.
  void idle() override;

 private:
  void save_state();

  std::unique_ptr<controllers::CrawlerPlanner> planner_;
  const std::int64_t period_ns_;
  const std::string state_file_;
  TickNodeSpec spec_;
  dds::GuidanceWriter guidance_writer_;
  dds::ManeuverRequestReader requests_;
  WriterOutput<dds::GuidanceWriter> output_;
  core::Guidance guidance_, last_safe_;  // the tick's, and the last one sent
  std::uint64_t saved_version_ = 0;
};

}  // namespace tecs::nodes
