#include "tecs/nodes/recorder.hpp"
#include "tecs/nodes/cli_checks.hpp"

#include <chrono>
#include <csignal>
#include <thread>

#include "tecs/core/node_names.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/readers.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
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

constexpr const char* kNoWriter = "no writer of the run";
constexpr const char* kWriteFailed = "a write that failed";

// Step 3 on: drains every 10 ms until the final tick (and the writers leave), a signal or the duration.
std::string record_until_done(RecordingSession& session, const RecorderOptions& opt, Clock::time_point wall_start) {
  RecordingPump pump(session, opt.flush_interval_s);
  auto final_deadline = Clock::time_point::max();
  bool run_seen = false;  // a writer of a per-tick topic (a running stack) has been matched
  for (;;) {
    if (exec::stop_requested()) return "a signal";
    try {
      pump.beat();
    } catch (const std::exception& e) {  // a full disk: the file is closed valid at its last whole chunk
      exec::log::error("recording: {}", e.what());
      return kWriteFailed;
    }
    const auto now = Clock::now();
    run_seen = run_seen || session.writers_left({});
    if (!run_seen && opt.idle_timeout_s > 0 && now - wall_start > seconds(opt.idle_timeout_s)) return kNoWriter;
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

// A line for the user of `tecs record` on stdout; a recorder node started by a launcher logs it.
void announce(const RecorderOptions& opt, const std::string& line) {
  if (opt.announce) {
    exec::say("tecs record: {}", line);
  } else {
    exec::log::info("{}", line);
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
      ->check(positive_number());
  app.add_option("--wait-for", o.wait_for,
                 "TOPIC[=N]: before opening the telemetry topics, wait until N (default 1) writers of TOPIC are matched; repeatable");
  app.add_option("--scenario", o.scenario, "Publish this scenario on tecs/Scenario (transient-local), so it is recorded")
      ->check(CLI::ExistingFile);
  app.add_option("--match-timeout", o.match_timeout_s, "Seconds to wait for the --wait-for writers")->check(positive_number());
  app.add_option("--compression", o.choice.compression, "Chunk compression: zstd, lz4 or none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  app.add_option("--chunk-size", o.choice.chunk_size_bytes, "Uncompressed bytes per chunk")->check(CLI::Range(1024, 1 << 30));
  app.add_option("--flush-interval", o.flush_interval_s, "Close a chunk at least this often [wall s]")->check(positive_number());
  app.add_option("--duration", o.max_duration_s, "Stop after this many wall seconds (default: no limit)")->check(non_negative_number());
  app.add_option("--idle-timeout", o.idle_timeout_s,
                 "Give up (exit 2) when no writer of the run's per-tick topics is matched within this many seconds (0: wait on)")
      ->check(non_negative_number())
      ->capture_default_str();
  app.add_option("--linger", o.linger_s, "After the final tick: record until the writers are gone, at most this long [s]")
      ->check(non_negative_number());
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
  announce(opt, fmt::format("recording {} topics on DDS domain {}, partition {} to {}; waiting up to {} s (--idle-timeout) for the run",
                            session.topic_count(), opt.dds.domain, opt.dds.partition, opt.out_file, opt.idle_timeout_s));
  wait_for_writers(session, opt, waits);  // 2.
  std::this_thread::sleep_for(std::chrono::duration<double>(opt.settle_s));
  session.open_readers(true);  // 3. telemetry, the time master's tick marker last
  const std::string stopped_by = record_until_done(session, opt, wall_start);
  // What is in flight still comes in.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (stopped_by != kWriteFailed) session.drain();
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const RecordingResult r = session.finish(stopped_by, wall_s, opt.stats_file);
  announce(opt, fmt::format("{}: {} messages, {} bytes in {:.1f} s, stopped by {}; {} lost", opt.out_file, r.messages, r.file_bytes, wall_s,
                            stopped_by, r.lost));
  if (stopped_by == kNoWriter) {
    announce(opt, fmt::format("no writer of the run on DDS domain {}, partition {} within {} s: nothing recorded", opt.dds.domain,
                              opt.dds.partition, opt.idle_timeout_s));
    return core::exit_code(core::ExitStatus::bad_input);
  }
  if (r.lost > 0 || r.write_error || stopped_by == kWriteFailed) return core::exit_code(core::ExitStatus::lost_data);
  return core::exit_code(stopped_by == "a signal" ? core::ExitStatus::stopped : core::ExitStatus::success);
}

}  // namespace tecs::nodes
