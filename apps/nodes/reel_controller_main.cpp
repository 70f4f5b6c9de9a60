// tecs-reel-controller: any reel-controller implementation, by name, behind DDS. It owns every
// actuator: for each tick it reads the plant's tecs/SensorFrame and the planner's tecs/Guidance
// and writes one tecs/ActuatorCommand (every reel and the crawler drive). Started by
// `tecs launch`, or by hand in place of it (`tecs launch --without reel-controller` prints the
// command line). Links the control laws and the executive, no plant code.
#include <string>

#include <CLI/CLI.hpp>

#include "node_options.hpp"
#include "node_scenario.hpp"
#include "tick_node.hpp"
#include "tecs/controllers/reel_controller.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/exec/log.hpp"
#include "guarded_main.hpp"

namespace {

struct Options {
  tecs::nodes::NodeOptions node;
  std::string controller;
  bool no_guidance = false;
  std::string source;  // its name on every topic; default reel-controller (reel-controller-standby with --standby)
  bool standby = false;
  std::int64_t from_tick = 0;  // the first tick it answers, activated on its frame
};

int run(const Options& opt) {
  using namespace tecs;
  dds::Domain domain = nodes::join_run(opt.node.dds);
  const nodes::NodeScenario ns = nodes::node_scenario(opt.node, domain);
  const core::Scenario& scenario = ns.scenario;
  auto controller = controllers::make_reel_controller(opt.controller.empty() ? scenario.control.reel_controller : opt.controller);
  controller->configure(scenario);
  const std::int64_t period_ns = core::control_timing(scenario.simulation).control_period_ns;
  const bool planned = scenario.crawler_index().has_value() && !opt.no_guidance;
  const std::string source = !opt.source.empty() ? opt.source : (opt.standby ? "reel-controller-standby" : "reel-controller");
  dds::Writer<tecs_msg_ActuatorCommand> commands(domain);
  {
    tecs_msg_ActuatorCommand key{};  // its instance, for the writer's life
    key.source = const_cast<char*>(source.c_str());
    commands.register_instance(key);
  }

  // The command of the tick, and the last safe one (all drives stopped until the first).
  core::ActuatorCommand command, last_safe;
  command.reel_rate_m_per_s.assign(scenario.segments.size(), 0.0);
  last_safe = command;
  nodes::TickNodeLaw law;
  law.node = source;
  law.reads_guidance = planned;
  law.needs_guidance = [planned](std::int64_t tick) { return planned && tick >= 1; };
  law.from_tick = opt.from_tick;
  law.compute = [&](const core::SensorFrame& f, const core::Guidance* g) {
    if (!controller->active()) controller->activate(f);
    controller->update(f.time_ns, period_ns, f, g, command);
    dds::write_actuator_command(commands, command, f.time_ns, source, dds::CommandOrigin::computed);
    last_safe.tick = command.tick;
    last_safe.crawler_rate_m_per_s = command.crawler_rate_m_per_s;
    std::copy(command.reel_rate_m_per_s.begin(), command.reel_rate_m_per_s.end(), last_safe.reel_rate_m_per_s.begin());
  };
  law.hold = [&](std::int64_t tick, std::int64_t time_ns) {
    last_safe.tick = tick;
    dds::write_actuator_command(commands, last_safe, time_ns, source, dds::CommandOrigin::held);
  };
  law.output_readers = [&] { return commands.matched_readers(); };
  law.output_retransmitted_bytes = [&] { return commands.retransmitted_bytes(); };
  return nodes::run_tick_node(law, opt.node, scenario, domain);
}

}  // namespace

namespace {
int run_main(int argc, char** argv) {
  Options opt;
  std::string names;
  for (const auto& n : tecs::controllers::reel_controller_names()) names += (names.empty() ? "" : ", ") + n;
  CLI::App app{
      "TECS reel controller node: every actuator's command, each tick, from the plant's sensors and the\n"
      "planner's guidance, over DDS.\n"
      "Example: tecs-reel-controller scenarios/station_keeping.yaml --domain 7 --partition tecs-1 --controller paper"};
  tecs::nodes::add_node_options(app, opt.node, "reel-controller", false);
  app.add_option("--controller", opt.controller, "Implementation: " + names + " (default: the scenario's)");
  app.add_flag("--no-guidance", opt.no_guidance,
               "Run without a crawler planner: no tecs/Guidance is read, no feed-forward (default: read it when the "
               "scenario has a crawler)");
  app.add_option("--source", opt.source,
                 "Its name on tecs/ActuatorCommand, tecs/NodeStatus and tecs/RateGroupHealth (default reel-controller; "
                 "reel-controller-standby with --standby)");
  app.add_flag("--standby", opt.standby,
               "A hot standby: computes every tick; the plant applies its commands only if the active controller is lost");
  app.add_option("--from-tick", opt.from_tick,
                 "The first tick it answers, activated on that tick's frame (a controller swapped in at a tick)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    const tecs::exec::log::Session log(!opt.source.empty() ? opt.source : (opt.standby ? "reel-controller-standby" : "reel-controller"),
                                       opt.node.log);
    return run(opt);
  } catch (const std::exception& e) {
    tecs::exec::log::error("{}", e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  return tecs::apps::guarded_main("tecs-reel-controller", [&] { return run_main(argc, argv); });
}
