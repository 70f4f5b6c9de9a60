// tecs-crawler: the MHT crawler planner behind DDS, the guidance node. From each tick's
// tecs/SensorFrame it plans the next tick and writes its tecs/Guidance (planned travel and
// speed, the crawler's and every reel's feed-forward); maneuvers come from the scenario or from
// the tecs/ManeuverRequest topic. Links the control laws and the executive, no plant code.
#include <cstdio>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "node_options.hpp"
#include "node_scenario.hpp"
#include "tick_node.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/crawler_planner.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/core/text_file.hpp"
#include "guarded_main.hpp"

namespace {

// The planner's state file (its non-volatile memory): written whole, atomically (a new file
// renamed over the old), when its state changes, so that a planner started again mid-run flies
// on where the one before was.
void save_state(const std::string& path, const std::string& state) { tecs::core::write_text_file_atomically(path, state); }

int run(const tecs::nodes::NodeOptions& opt, const std::string& state_file) {
  using namespace tecs;
  dds::Domain domain = nodes::join_run(opt.dds);
  const nodes::NodeScenario ns = nodes::node_scenario(opt, domain);
  const core::Scenario& scenario = ns.scenario;
  auto planner = controllers::make_crawler_planner("mht");
  planner->configure(scenario);
  if (!state_file.empty() && std::filesystem::exists(state_file)) {
    planner->restore_plan(core::read_text_file(state_file));
    tecs::exec::log::warn("resumed from {}", state_file);
  }
  std::uint64_t saved_version = planner->plan_version();
  if (!state_file.empty()) save_state(state_file, planner->plan_state());
  const std::int64_t period_ns = core::control_timing(scenario.simulation).control_period_ns;
  dds::Writer<tecs_msg_Guidance> guidance_writer(domain);
  dds::Reader<tecs_msg_ManeuverRequest> requests(domain, /*keep_all=*/true);  // two requests in one tick: both kept

  core::Guidance guidance, last_safe;  // the tick's, and the last one sent
  guidance.reel_feedforward_m_per_s.assign(scenario.segments.size(), 0.0);
  last_safe = guidance;
  nodes::TickNodeLaw law;
  law.node = "crawler";
  law.needs_guidance = [](std::int64_t) { return false; };
  law.compute = [&](const core::SensorFrame& f, const core::Guidance*) {
    if (!planner->active()) planner->activate(f);
    planner->update(f.time_ns, period_ns, f, guidance);
    dds::write_guidance(guidance_writer, guidance, guidance.tick * period_ns);
    last_safe = guidance;
    // A maneuver started or arrived: kept before anything else can happen (not real-time
    // safe, and only then).
    if (!state_file.empty() && planner->plan_version() != saved_version) {
      save_state(state_file, planner->plan_state());
      saved_version = planner->plan_version();
    }
  };
  law.hold = [&](std::int64_t tick, std::int64_t) {
    last_safe.tick = tick + 1;
    last_safe.planned_from_tick = tick;
    dds::write_guidance(guidance_writer, last_safe, last_safe.tick * period_ns);
  };
  law.idle = [&] {
    requests.take([&](const tecs_msg_ManeuverRequest& r) {
      try {
        planner->request(dds::from_msg(r));
        if (!state_file.empty()) {
          save_state(state_file, planner->plan_state());
          saved_version = planner->plan_version();
        }
        tecs::exec::log::info("maneuver request {} accepted", r.request_id);
      } catch (const std::exception& e) {
        tecs::exec::log::error("maneuver request {} refused: {}", r.request_id, e.what());
      }
    });
  };
  law.output_readers = [&] { return guidance_writer.matched_readers(); };
  law.output_retransmitted_bytes = [&] { return guidance_writer.retransmitted_bytes(); };
  return nodes::run_tick_node(law, opt, scenario, domain);
}

}  // namespace

namespace {
int run_main(int argc, char** argv) {
  tecs::nodes::NodeOptions opt;
  std::string state_file;
  CLI::App app{
      "TECS crawler planner node: the elevator's MHT law over DDS; plans each tick's tecs/Guidance from the\n"
      "sensors of the tick before; takes the scenario's maneuver or tecs/ManeuverRequest samples.\n"
      "Example: tecs-crawler scenarios/crawl_1km_to_5km.yaml --domain 7 --partition tecs-1"};
  tecs::nodes::add_node_options(app, opt, "crawler", false);
  app.add_option("--state-file", state_file,
                 "Keep the planner's state (the maneuver it flies) in this file, and resume from it if it is there (a "
                 "planner restarted mid-run)");
  CLI11_PARSE(app, argc, argv);
  try {
    const tecs::exec::log::Session log("crawler", opt.log);
    return run(opt, state_file);
  } catch (const std::exception& e) {
    tecs::exec::log::error("{}", e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  return tecs::apps::guarded_main("tecs-crawler", [&] { return run_main(argc, argv); });
}
