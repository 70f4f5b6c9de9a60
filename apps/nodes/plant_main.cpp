// tecs-plant: the plant library behind DDS, and the time master. Each tick k it publishes the
// sensors of k (tecs/SensorFrame), then waits for the one actuator command of tick k
// (tecs/ActuatorCommand, lockstep), or paces the ticks on its rate group and holds the last
// command when one is late (real time). It publishes the scenario and the run's state
// (tecs/Scenario, tecs/RunControl). Links the plant and the executive, no control law. It writes the run's
// output folder (the same as `tecs run`), flushing every row, and says which peer it is
// waiting for, and since which tick, instead of hanging.
#include <string>

#include <CLI/CLI.hpp>

#include "tecs/core/node_names.hpp"
#include "tecs/nodes/cli_checks.hpp"

#include "tecs/exec/log.hpp"
#include "tecs/nodes/guarded_main.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/plant_node.hpp"

namespace {
int run_main(int argc, char** argv) {
  tecs::nodes::PlantNodeOptions opt;
  CLI::App app{
      "TECS plant node: simulates the scenario's plant and serves it over DDS at the control rate.\n"
      "Example: tecs-plant scenarios/crawl_1km_to_5km.yaml --domain 7 --partition tecs-1 --out out/crawl"};
  tecs::nodes::add_node_options(app, opt.node, std::string(tecs::core::names::kPlant));
  app.add_option("--out", opt.out_dir, "Output folder (timeseries.csv, summary.json)")->required();
  tecs::nodes::add_time_mode_option(app, opt.mode, "lockstep (deterministic, as fast as the loop goes) or realtime (paced)");
  app.add_flag("--no-reel-controller", opt.without_reel_controller, "Do not wait for tecs/ActuatorCommand: open loop, every drive stopped");
  app.add_option("--source", opt.source, "The reel controller (its source name) applied from tick 0 (default reel-controller)");
  app.add_option("--standby-source", opt.standby_sources,
                 "A standby reel controller to fail over to when the active one is lost; repeatable, in order")
      ->take_all();
  app.add_option("--handover", opt.handovers,
                 "TICK:SOURCE: apply that reel controller's commands from that tick on, as a tecs/HandoverRequest; repeatable");
  app.add_option("--handover-timeout", opt.handover_timeout_s,
                 "Lockstep: seconds a controller handed over to may take to answer before the previous one goes on")
      ->check(tecs::nodes::positive_number());
  app.add_option("--failover-ticks", opt.failover_ticks,
                 "Real time: ticks the active controller may miss in a row before a standby that answers takes over")
      ->check(tecs::nodes::positive_number());
  app.add_option("--expect-peers", opt.expected_frame_readers,
                 "tecs/SensorFrame readers to wait for before the first tick (default: the reel controller, and the "
                 "crawler planner when the scenario has a crawler; none with --no-reel-controller)");
  app.add_option("--expect-instance-readers", opt.expected_instance_readers,
                 "Readers of the per-instance telemetry topics (SegmentTelemetry, AccelSample, NavSample) to wait for "
                 "before the first tick (a recorder of them; default 0)")
      ->check(tecs::nodes::non_negative_number());
  app.add_option("--record", opt.recording.file,
                 "Record the run's topics to this MCAP file from inside the plant, off its hot path (tecs launch does; "
                 "docs/tools.md)");
  app.add_option("--record-topics", opt.recording.choice.topics, "Topics to record (default: every TECS topic)");
  app.add_option("--record-every", opt.recording.choice.record_every,
                 "Of the per-tick topics (telemetry, commands, guidance) record only ticks that are multiples of N")
      ->check(tecs::nodes::positive_number());
  app.add_option("--record-compression", opt.recording.choice.compression, "Chunk compression: zstd, lz4 or none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  app.add_option("--record-cpus", opt.recording.cpus, "CPUs of the recording thread (default: the plant's)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1023));
  CLI11_PARSE(app, argc, argv);
  opt.recording.choice.first_tick = 0;
  opt.recording.choice.commands_every_tick = opt.mode == tecs::dds::TimeMode::lockstep;
  try {
    const tecs::exec::log::Session log(std::string(tecs::core::names::kPlant), opt.node.log);
    return tecs::core::exit_code(tecs::nodes::run_plant_node(opt));
  } catch (const std::exception& e) {
    tecs::exec::log::error("{}", e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  return tecs::nodes::guarded_main("tecs-plant", [&] { return run_main(argc, argv); });
}
