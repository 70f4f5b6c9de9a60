#include "plant_node.hpp"

#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "plant_cycle.hpp"
#include "plant_drivers.hpp"
#include "real_time_priority.hpp"

#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/signals.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/plant/plant.hpp"
#include "tecs/plant/run_output.hpp"

namespace tecs::nodes {

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

}  // namespace

int run_plant_node(const PlantNodeOptions& opt) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const core::Scenario scenario = core::load_scenario(opt.node.scenario_path);
  plant::Plant plant(scenario);
  plant::RunOutput output(opt.out_dir, scenario);
  const bool realtime = opt.mode == "realtime";
  const bool want_reel = !opt.without_reel_controller;
  const bool want_crawler = !opt.without_crawler && scenario.crawler_index().has_value();

  dds::Domain domain(opt.node.domain, dds::load_config(opt.node.dds_config), opt.node.partition);
  dds::enable_write_batching();  // publish_telemetry flushes each tick
  dds::TelemetryWriters telemetry(domain, scenario.segments.size(), scenario.bodies.size());
  dds::Reader<tecs_msg_ReelCommand> reel_commands(domain);
  dds::Reader<tecs_msg_CrawlerCommand> crawler_commands(domain);
  dds::StatusWriter status(domain, "plant");

  // Wait until every peer is matched, so the first tick is not lost.
  const std::uint32_t readers_needed = static_cast<std::uint32_t>(
      opt.expected_telemetry_readers >= 0 ? opt.expected_telemetry_readers : (want_reel ? 1 : 0) + (want_crawler ? 1 : 0));
  status.write(-1, dds::NodeState::starting, "waiting for peers");
  const std::int64_t match_deadline = monotonic_ns() + static_cast<std::int64_t>(opt.node.match_timeout_s * 1e9);
  // The nodes read only tecs/PlantTick; a recorder of the per-instance topics must have matched
  // those too.
  const std::uint32_t keyed_readers_needed = static_cast<std::uint32_t>(opt.expected_instance_readers);
  auto peers_matched = [&] {
    return telemetry.tick.matched_readers() >= readers_needed &&
           telemetry.segments.matched_readers() >= keyed_readers_needed &&
           telemetry.accel.matched_readers() >= keyed_readers_needed &&
           telemetry.nav.matched_readers() >= keyed_readers_needed && (!want_reel || reel_commands.matched_writers() > 0) &&
           (!want_crawler || crawler_commands.matched_writers() > 0);
  };
  while (!peers_matched()) {
    if (g_stop) return 2;
    if (monotonic_ns() > match_deadline) {
      std::string missing;
      if (want_reel && reel_commands.matched_writers() == 0) missing += " reel-controller";
      if (want_crawler && crawler_commands.matched_writers() == 0) missing += " crawler";
      if (telemetry.tick.matched_readers() < readers_needed) missing += " (tecs/PlantTick readers)";
      if (telemetry.segments.matched_readers() < keyed_readers_needed || telemetry.accel.matched_readers() < keyed_readers_needed ||
          telemetry.nav.matched_readers() < keyed_readers_needed)
        missing += " (per-instance telemetry readers)";
      std::cerr << "tecs-plant: error: peers not matched within " << opt.node.match_timeout_s << " s:" << missing
                << " (domain " << domain.id() << ", partition " << domain.partition() << ")\n";
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  const auto& timing = plant.timing();
  output.write(plant.measure());
  const std::int64_t start_ns = monotonic_ns() + 20'000'000;
  PlantCycle cycle(scenario, plant, output, telemetry, status, want_reel, want_crawler, start_ns);
  const DriverContext context{cycle,     reel_commands,           crawler_commands, status,   want_reel,
                              want_crawler, opt.node.peer_timeout_s, timing.control_period_ns, start_ns, &g_stop};
  PeriodErrorHistogram period_errors_ns;
  const std::string status_text = realtime ? run_realtime(context, period_errors_ns) : run_lockstep(context);
  cycle.finish_progress();
  if (status_text == "completed") cycle.publish(true);  // the final tick: the nodes may stop
  const dds::TickHealth& health = cycle.health();
  const double wall_s = static_cast<double>(monotonic_ns() - start_ns) * 1e-9;
  output.finish(plant.measure(), plant.integrator().stats(), plant.initial_equilibrium(), wall_s, status_text,
                plant.models_not_applied());

  // The rate group's report: beside summary.json, so a run's health is in its folder.
  nlohmann::json rg;
  rg["mode"] = opt.mode;
  rg["ticks"] = plant.tick();
  rg["control_period_ns"] = timing.control_period_ns;
  rg["late_commands"] = health.late_commands;
  rg["overruns"] = health.overruns;
  rg["max_cycle_ns"] = health.max_cycle_ns;
  rg["scheduling"] = scheduling_of_this_thread();  // the rate group's (--rt-priority)
  rg["wall_time_s"] = wall_s;
  rg["ticks_per_wall_second"] = wall_s > 0.0 ? static_cast<double>(plant.tick()) / wall_s : 0.0;
  // The same second by second (whole seconds only): the median is the stack's own pace, the
  // minimum the host's worst stall.
  const WallSecondTicks::Summary each = cycle.ticks_each_second();
  rg["ticks_in_each_wall_second"] = {{"seconds", each.seconds}, {"min", each.min}, {"median", each.median}, {"max", each.max}};
  if (period_errors_ns.count() > 0) {
    // Median and p99 to within 1/128 (exact below 128 ns), minimum and maximum exact
    // (period_error_histogram.hpp).
    rg["period_error_ns"] = {{"median", period_errors_ns.quantile(0.5)}, {"p99", period_errors_ns.quantile(0.99)},
                             {"max", period_errors_ns.max()}, {"min", period_errors_ns.min()}};
  }
  std::ofstream(std::filesystem::path(opt.out_dir) / "rate_group.json") << rg.dump(2) << "\n";
  status.write(plant.tick(), status_text == "completed" ? dds::NodeState::finished : dds::NodeState::failed, status_text);
  std::cout << "tecs-plant: " << scenario.name << ": " << status_text << " at tick " << plant.tick() << ", " << wall_s
            << " s wall\n";
  if (status_text == "completed") return 0;
  return g_stop ? 2 : 1;
}

}  // namespace tecs::nodes
