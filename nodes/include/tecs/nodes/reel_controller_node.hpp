#pragma once
// The reel controller's law behind the node runtime (tick_law.hpp): any reel-controller
// implementation, by name, owning every actuator. For each tick it reads the plant's sensors and
// the planner's guidance and writes one tecs/ActuatorCommand (every reel and the crawler drive)
// under its source name; holding, it sends the last safe command again (all drives stopped
// until the first). tecs-reel-controller is this and its command line.

#include <cstdint>
#include <memory>
#include <string>

#include "tecs/controllers/reel_controller.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/nodes/tick_law.hpp"

namespace tecs::nodes {

struct ReelControllerNodeOptions {
  std::string controller;      //!< the implementation (empty: the scenario's)
  std::string source;          //!< its name on every topic
  bool read_guidance = true;   //!< false: no planner (no tecs/Guidance read, no feed-forward)
  std::int64_t from_tick = 0;  //!< the first tick it answers, activated on its frame
};

class ReelControllerLaw final : public TickLaw {
 public:
  ReelControllerLaw(const core::Scenario& scenario, const ReelControllerNodeOptions& options, const dds::Domain& domain);

  //! What the runtime is told of it: name, inputs, first tick.
  const TickNodeSpec& spec() const { return spec_; }
  const NodeOutput& output() const { return output_; }

  bool needs_guidance(std::int64_t tick) const override { return spec_.reads_guidance && tick >= 1; }
  void activate(const core::SensorFrame& frame) override;
  CycleResult cycle(const core::SensorFrame& frame, const core::Guidance* guidance) override;
  void hold(std::int64_t tick, std::int64_t time_ns) override;
  void deactivate() override;

 private:
  std::unique_ptr<controllers::ReelController> controller_;
  const std::int64_t period_ns_;
  TickNodeSpec spec_;
  dds::ActuatorCommandWriter commands_;
  WriterOutput<dds::ActuatorCommandWriter> output_;
  core::ActuatorCommand command_, last_safe_;  // the tick's, and the last safe one
};

}  // namespace tecs::nodes
