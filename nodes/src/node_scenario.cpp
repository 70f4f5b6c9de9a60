#include "tecs/nodes/node_scenario.hpp"

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/exec/clock.hpp"
#include "tecs/nodes/peer_wait.hpp"

namespace tecs::nodes {

NodeScenario node_scenario(const NodeOptions& opt, const dds::Domain& domain) {
  NodeScenario n;
  if (!opt.scenario_path.empty()) {
    n.source = opt.scenario_path;
    n.yaml = core::read_text_file(opt.scenario_path);
    n.scenario = core::parse_scenario(n.yaml, opt.scenario_path);
    return n;
  }
  n.source = "tecs/Scenario (domain " + std::to_string(domain.id()) + ", partition " + domain.partition() + ")";
  dds::ScenarioReader reader(domain);
  bool got = false;
  const auto missing = [&] {
    reader.take([&](std::string_view yaml) {
      if (got) return;
      n.yaml = yaml;
      got = true;
    });
    return got ? std::string() : " a tecs/Scenario sample";
  };
  if (wait_for_peers(missing, opt.match_timeout_s) != PeerWait::matched) {
    throw std::runtime_error("no scenario file given and no " + n.source + " sample within " + std::to_string(opt.match_timeout_s) +
                             " s (is the plant running?)");
  }
  n.scenario = core::parse_scenario(n.yaml, n.source);
  return n;
}

}  // namespace tecs::nodes
