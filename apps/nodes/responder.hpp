#pragma once
// The loop of a node that answers the plant's ticks (reel controller, crawler planner):
// hand each tick's frame (its tecs/PlantTick sample) to the node's law, until the plant's
// final tick. It reports a plant that goes silent (which tick it last saw, for how long) and
// publishes a heartbeat.
//
// Threads: the answer runs on DDS's receive thread, in a DataListener, as the tick's sample
// is delivered: the command leaves with no thread hand-off (docs/dds.md, speed). The
// calling thread supervises: heartbeats, a silent plant, signals, the end of the run. The
// node's law is called from one thread at a time only (answer and idle share a lock).

#include <functional>
#include <string>

#include "node_options.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/domain.hpp"

namespace tecs::nodes {

//! Calls answer(frame) for every complete tick until the final one; returns the exit status
//! (0: the plant finished; 1: the plant was lost or answer failed; 2: stopped by a signal).
//! idle() is called before each tick is answered and every 100 ms while waiting (say, to take
//! maneuver requests), under the same lock as answer.
int respond_to_ticks(const std::string& node_name, const NodeOptions& options, const core::Scenario& scenario,
                     const dds::Domain& domain, const std::function<void(const core::SensorFrame&)>& answer,
                     const std::function<void()>& idle = {});

}  // namespace tecs::nodes
