#pragma once
// The scenario a node configures from: its file when one is named, else the run's
// tecs/Scenario sample (transient-local: the plant publishes it before its first tick, so a
// node on another host needs no file). Either way it is parsed and checked as a file is, and a
// bad one is refused naming where it came from.

#include <string>

#include "tecs/core/scenario.hpp"
#include "tecs/dds/domain.hpp"
#include "tecs/nodes/node_options.hpp"

namespace tecs::nodes {

struct NodeScenario {
  core::Scenario scenario;
  std::string yaml;    //!< its text
  std::string source;  //!< the file, or "tecs/Scenario (domain D, partition P)"
};

//! Throws std::runtime_error when no tecs/Scenario sample comes within the match timeout.
NodeScenario node_scenario(const NodeOptions& options, const dds::Domain& domain);

}  // namespace tecs::nodes
