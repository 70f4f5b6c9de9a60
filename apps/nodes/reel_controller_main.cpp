// tecs-reel-controller: any reel-controller implementation, by name, behind DDS
// (tecs/nodes/reel_controller_node.hpp on the node runtime). It owns every actuator: for each
// tick it reads the plant's tecs/SensorFrame and the planner's tecs/Guidance and writes one
// tecs/ActuatorCommand. Started by `tecs launch`, or by hand in place of it (`tecs launch
// --without reel-controller` prints the command line). Links the control laws and the
// executive, no plant code.
#include <string>

#include <CLI/CLI.hpp>

#include "tecs/core/node_names.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/nodes/guarded_main.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/node_scenario.hpp"
#include "tecs/nodes/reel_controller_node.hpp"
#include "tecs/nodes/tick_node.hpp"

namespace {

using namespace tecs;

struct Options {
  nodes::NodeOptions node;
  nodes::ReelControllerNodeOptions law;
  bool no_guidance = false;
  bool standby = false;
};

int run(Options& opt) {
  if (opt.law.source.empty()) opt.law.source = std::string(opt.standby ? core::names::kStandbyController : core::names::kReelController);
  opt.law.read_guidance = !opt.no_guidance;
  const exec::log::Session log(opt.law.source, opt.node.log);
  dds::Domain domain = nodes::join_run(opt.node.dds);
  const nodes::NodeScenario ns = nodes::node_scenario(opt.node, domain);
  nodes::ReelControllerLaw law(ns.scenario, opt.law, domain);
  return core::exit_code(nodes::run_tick_node(law, law.output(), law.spec(), opt.node, ns.scenario, domain));
}

void add_options(CLI::App& app, Options& opt) {
  std::string names;
  for (const auto& n : controllers::reel_controller_names()) names += (names.empty() ? "" : ", ") + n;
  nodes::add_node_options(app, opt.node, std::string(core::names::kReelController), false);
  app.add_option("--controller", opt.law.controller, "Implementation: " + names + " (default: the scenario's)");
  app.add_flag("--no-guidance", opt.no_guidance,
               "Run without a crawler planner: no tecs/Guidance is read, no feed-forward (default: read it when the "
               "scenario has a crawler)");
  app.add_option("--source", opt.law.source,
                 "Its name on tecs/ActuatorCommand, tecs/NodeStatus and tecs/RateGroupHealth (default reel-controller; "
                 "reel-controller-standby with --standby)");
  app.add_flag("--standby", opt.standby,
               "A hot standby: computes every tick; the plant applies its commands only if the active controller is lost");
  app.add_option("--from-tick", opt.law.from_tick,
                 "The first tick it answers, activated on that tick's frame (a controller swapped in at a tick)")
      ->check(nodes::non_negative_number());
}

int run_main(int argc, char** argv) {
  Options opt;
  CLI::App app{
      "TECS reel controller node: every actuator's command, each tick, from the plant's sensors and the\n"
      "planner's guidance, over DDS.\n"
      "Example: tecs-reel-controller scenarios/station_keeping.yaml --domain 7 --partition tecs-1 --controller paper"};
  add_options(app, opt);
  CLI11_PARSE(app, argc, argv);
  try {
    return run(opt);
  } catch (const std::exception& e) {
    exec::log::error("{}", e.what());
    return core::exit_code(core::ExitStatus::failed);
  }
}

}  // namespace

int main(int argc, char** argv) {
  return tecs::nodes::guarded_main("tecs-reel-controller", [&] { return run_main(argc, argv); });
}
