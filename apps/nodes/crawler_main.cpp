// tecs-crawler: the MHT crawler planner behind DDS, the guidance node
// (tecs/nodes/crawler_node.hpp on the node runtime). From each tick's tecs/SensorFrame it plans
// the next tick and writes its tecs/Guidance; maneuvers come from the scenario or from the
// tecs/ManeuverRequest topic. Links the control laws and the executive, no plant code.
#include <string>

#include <CLI/CLI.hpp>

#include "tecs/core/node_names.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/nodes/crawler_node.hpp"
#include "tecs/nodes/guarded_main.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/node_scenario.hpp"
#include "tecs/nodes/tick_node.hpp"

namespace {

using namespace tecs;

int run(const nodes::NodeOptions& opt, const std::string& state_file) {
  const exec::log::Session log(std::string(core::names::kCrawler), opt.log);
  dds::Domain domain = nodes::join_run(opt.dds);
  const nodes::NodeScenario ns = nodes::node_scenario(opt, domain);
  nodes::CrawlerLaw law(ns.scenario, state_file, domain);
  return core::exit_code(nodes::run_tick_node(law, law.output(), law.spec(), opt, ns.scenario, domain));
}

int run_main(int argc, char** argv) {
  nodes::NodeOptions opt;
  std::string state_file;
  CLI::App app{
      "TECS crawler planner node: the elevator's MHT law over DDS; plans each tick's tecs/Guidance from the\n"
      "sensors of the tick before; takes the scenario's maneuver or tecs/ManeuverRequest samples.\n"
      "Example: tecs-crawler scenarios/crawl_1km_to_5km.yaml --domain 7 --partition tecs-1"};
  nodes::add_node_options(app, opt, std::string(core::names::kCrawler), false);
  app.add_option("--state-file", state_file,
                 "Keep the planner's state (the maneuver it flies) in this file, and resume from it if it is there (a "
                 "planner restarted mid-run)");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(opt, state_file);
  } catch (const std::exception& e) {
    exec::log::error("{}", e.what());
    return core::exit_code(core::ExitStatus::failed);
  }
}

}  // namespace

int main(int argc, char** argv) {
  return tecs::nodes::guarded_main("tecs-crawler", [&] { return run_main(argc, argv); });
}
