#include "tecs/nodes/recorder.hpp"

#include <chrono>
#include <csignal>
#include <thread>

#include "tecs/core/node_names.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/peer_wait.hpp"

namespace tecs::nodes {

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

// The scenario on tecs/Scenario (transient-local), for a plant that does not publish it.
std::optional<dds::ScenarioWriter> publish_scenario(const dds::Domain& domain, const std::optional<std::string>& path) {
  if (!path) return std::nullopt;
  const std::string yaml = core::read_text_file(*path);
  const core::Scenario sc = core::parse_scenario(yaml, *path);  // refuse a bad one
  std::optional<dds::ScenarioWriter> writer(std::in_place, domain);
  writer->write(sc.name, yaml, -1);  // before the first tick
  return writer;
}

// Step 2: until the --wait-for writers are matched (or the time is up), recording meanwhile.
void wait_for_writers(RecordingSession& session, const RecorderOptions& opt,
                      const std::vector<std::pair<std::string, std::uint32_t>>& waits) {
  const PeerWait wait =
      wait_for_peers([&] { return session.unmatched(waits); }, opt.match_timeout_s, std::chrono::milliseconds(5), [&] { session.drain(); });
  if (wait == PeerWait::timed_out) {
    exec::log::warn("recording: writers not matched within {} s:{}; recording anyway (their first samples may be missed)",
                    opt.match_timeout_s, session.unmatched(waits));
  }
}

// Step 3 on: drains every 10 ms until the final tick (and the writers leave), a signal or the duration.
std::string record_until_done(RecordingSession& session, const RecorderOptions& opt, Clock::time_point wall_start) {
  RecordingPump pump(session, opt.flush_interval_s);
  auto final_deadline = Clock::time_point::max();
  for (;;) {
    if (exec::stop_requested()) return "a signal";
    pump.beat();
    const auto now = Clock::now();
    if (session.final_seen()) {
      // The writers of the run leave after the final tick (the nodes stop, replay exits once
      // everything is acknowledged): until then, resent samples may still come in.
      if (final_deadline == Clock::time_point::max()) final_deadline = now + seconds(opt.linger_s);
      const bool writers_left = session.writers_left({});
      if (!writers_left || now >= final_deadline) {
        if (writers_left) exec::log::warn("recording: writers still matched {} s after the final tick; stopping", opt.linger_s);
        return "the final tick";
      }
    }
    if (opt.max_duration_s > 0 && now - wall_start > seconds(opt.max_duration_s)) return "--duration";
  }
}

}  // namespace

void add_recorder_options(CLI::App& app, RecorderOptions& o) {
  add_dds_options(app, o.dds, std::string(core::names::kRecorder));
  app.add_option("--out", o.out_file, "MCAP file to write (its folder is created)")->required();
  app.add_option("--stats", o.stats_file, "Statistics JSON (default: beside the MCAP file, <name>.json)");
  app.add_option("--topics", o.choice.topics, "Topics to record (default: every TECS topic)");
  app.add_option("--record-every", o.choice.record_every,
                 "Of the per-tick topics (telemetry, commands, guidance) record only ticks that are multiples of N")
      ->check(CLI::PositiveNumber);
  app.add_option("--wait-for", o.wait_for,
                 "TOPIC[=N]: before opening the telemetry topics, wait until N (default 1) writers of TOPIC are matched; repeatable");
  app.add_option("--scenario", o.scenario, "Publish this scenario on tecs/Scenario (transient-local), so it is recorded")
      ->check(CLI::ExistingFile);
  app.add_option("--match-timeout", o.match_timeout_s, "Seconds to wait for the --wait-for writers")->check(CLI::PositiveNumber);
  app.add_option("--compression", o.choice.compression, "Chunk compression: zstd, lz4 or none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  app.add_option("--chunk-size", o.choice.chunk_size_bytes, "Uncompressed bytes per chunk")->check(CLI::Range(1024, 1 << 30));
  app.add_option("--flush-interval", o.flush_interval_s, "Close a chunk at least this often [wall s]")->check(CLI::PositiveNumber);
  app.add_option("--duration", o.max_duration_s, "Stop after this many wall seconds (default: no limit)")->check(CLI::NonNegativeNumber);
  app.add_option("--linger", o.linger_s, "After the final tick: record until the writers are gone, at most this long [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--first-tick", o.choice.first_tick,
                 "The run's first tick (tecs launch: 0): samples of earlier ticks missing count as lost");
  app.add_flag("--commands-every-tick", o.choice.commands_every_tick,
               "Command topics answer every tick (lockstep): a tick without a command counts as a lost sample");
  app.add_flag("!--no-stop-on-final", o.choice.stop_on_final_tick, "Keep recording after a sample with final_tick = true");
  add_cpus_option(app, o.cpus);
}

int run_recorder(const RecorderOptions& opt) {
  const exec::StopOnSignal stop_on_signal;
  const auto wall_start = Clock::now();
  std::vector<std::pair<std::string, std::uint32_t>> waits;
  for (const auto& w : opt.wait_for) waits.push_back(parse_wait_for(w));

  dds::Domain domain = join_run(opt.dds);
  RecordingSession session(domain, opt.out_file, opt.choice);
  session.unmatched(waits);     // refuses a --wait-for topic that is not recorded
  session.open_readers(false);  // 1. everything but telemetry
  const auto scenario_writer = publish_scenario(domain, opt.scenario);
  exec::log::info("recording {} topics on DDS domain {}, partition {} to {}", session.topic_count(), opt.dds.domain, opt.dds.partition,
                  opt.out_file);
  wait_for_writers(session, opt, waits);  // 2.
  std::this_thread::sleep_for(std::chrono::duration<double>(opt.settle_s));
  session.open_readers(true);  // 3. telemetry, the time master's tick marker last
  const std::string stopped_by = record_until_done(session, opt, wall_start);
  // What is in flight still comes in.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  session.drain();
  const RecordingResult r = session.finish(stopped_by, std::chrono::duration<double>(Clock::now() - wall_start).count(), opt.stats_file);
  if (r.lost > 0) return 3;
  return stopped_by == "a signal" ? 2 : 0;
}

}  // namespace tecs::nodes
