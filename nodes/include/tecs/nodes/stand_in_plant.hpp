#pragma once
// The time master's side of a lockstep run for a node that answers ticks (tick_node.hpp) when
// no plant runs: `tecs verify --node` and `tecs replay` (the recorded inputs), and the node
// runtime's own tests (inputs made by the test). It publishes the scenario (for a node that
// configures from the topic) and the run control (running, lockstep; the end), waits for the
// node, and waits for each tick's answer with a deadline. What a tick's inputs are, and what an
// answer is, are the caller's: it writes the one and recognises the other.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "tecs/core/scenario.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/raw_endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/nodes/peer_wait.hpp"

namespace tecs::nodes {

class StandInPlant {
 public:
  //! The run it stands in for: its ticks, period and time mode (tecs/RunControl says so to the
  //! node; verify and replay stand in for a lockstep run, a test for either).
  StandInPlant(const dds::Domain& domain, std::int64_t ticks, std::int64_t control_period_ns, dds::TimeMode mode = dds::TimeMode::lockstep);

  //! The scenario on tecs/Scenario (transient-local): as recorded, or a scenario and its text.
  void publish_scenario(std::span<const std::byte> recorded);
  void publish_scenario(const core::Scenario& scenario, const std::string& yaml);
  //! tecs/RunControl: running (call before the node is waited for: it learns the mode from it).
  void start();
  //! Until missing() is empty (the node's endpoints matched), a stop, or timeout_s.
  PeerWait wait_for_node(const std::function<std::string()>& missing, double timeout_s) const {
    return wait_for_peers(missing, timeout_s, std::chrono::milliseconds(5));
  }
  //! Until answered() (which takes what came and says whether tick's answer is among it) or
  //! timeout_s; false on timeout. Polls every 100 us.
  bool await_answer(const std::function<bool()>& answered, double timeout_s) const;
  //! The end of the run at `tick`: the node stops on it.
  void finish(std::int64_t tick, bool failed);

 private:
  const dds::Domain& domain_;
  dds::RunControlWriter run_control_;
  std::optional<dds::RawWriter> recorded_scenario_;
  std::optional<dds::ScenarioWriter> scenario_;
};

}  // namespace tecs::nodes
