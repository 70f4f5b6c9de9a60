// `tecs replay FILE --domain D --partition P`: publishes recorded topics back on DDS, each
// sample's CDR bytes as recorded (dds_writecdr), on a domain and partition of the user's choice
// (a run of its own: the built-in loopback configuration unless --dds-config).
//
//   --mode lockstep (default): the plant's sensors and the planner's guidance (or --topics),
//       tick by tick: every sample of tick k, then wait for the unit under test's answer of tick
//       k (--answer tecs/ActuatorCommand, stamp.tick == k; for --answer tecs/Guidance, planned a
//       tick ahead, stamp.tick == k + 1) before tick k+1. Only ticks with a sensor frame are
//       answered. Each answer is compared, byte for byte, with the recorded one: replaying a
//       recording of the same controller into a tecs-reel-controller node gives identical
//       answers — the hardware-in-the-loop check of docs/dds.md. Replay stands in for the
//       plant's run control: it publishes the recorded tecs/Scenario and a tecs/RunControl
//       (running, lockstep) before the first tick, and the end of the run after the last. Before
//       the first tick it waits for the answer's writer and for readers of --wait-readers
//       (default the sensor frame, which the nodes read).
//   --mode scaled: every sample at its recorded sim time, scaled by --rate (1 = real time).
//   --mode fast: as fast as DDS takes them (throughput).
// --start/--stop select ticks (by each sample's Stamp); --topics the topics.
// Exit status: 0 done (lockstep: every answer identical); 1 an answer differs or is missing;
// 2 bad input.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "commands.hpp"
#include "recording_decoders.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/raw_endpoints.hpp"
#include "tecs/dds/topic_registry.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::apps {

namespace {

struct ReplayOptions {
  std::string file;
  std::uint32_t domain = 0;
  std::string partition;
  std::string dds_config;
  std::string mode = "lockstep";
  std::vector<std::string> topics;
  std::string answer = "tecs/ActuatorCommand";
  std::vector<std::string> wait_readers = {"tecs/SensorFrame"};  // the nodes read it
  std::uint32_t expect_readers = 0;
  double rate = 1.0;
  std::optional<std::int64_t> start, stop;
  double answer_timeout_s = 10.0;
  double match_timeout_s = 30.0;
  int loops = 1;  // scaled and fast: publish the recording this many times over
};

using Clock = std::chrono::steady_clock;

// Topics whose samples belong to a tick in lockstep: the plant's sensors, the planner's guidance.
bool ticked_in_lockstep(dds::QosProfile p) { return p == dds::QosProfile::telemetry || p == dds::QosProfile::guidance; }

// What replay publishes in the plant's place around the ticks: the recorded scenario, the
// run's length and period (from the recorded run control).
struct RecordedRun {
  std::optional<recording::Bytes> scenario;
  std::int64_t ticks = 0, control_period_ns = 0;
};
RecordedRun recorded_run(recording::McapReader& reader, RecordingDecoders& decoders) {
  RecordedRun run;
  recording::MessageFilter f;
  f.topics = {"tecs/Scenario", "tecs/RunControl"};
  std::vector<cdr::Field> fields;
  reader.for_each_message(f, [&](const recording::MessageView& m) {
    if (m.channel.topic == "tecs/Scenario") {
      if (!run.scenario) run.scenario = recording::Bytes(m.data.begin(), m.data.end());
      return;
    }
    decoders.decode(m, fields);
    const cdr::Value* ticks = find_field(fields, "ticks");
    const cdr::Value* period = find_field(fields, "control_period_ns");
    if (ticks && period && run.ticks == 0) {
      run.ticks = ticks->i;
      run.control_period_ns = period->i;
    }
  });
  return run;
}

const dds::TopicInfo* find_topic(const std::string& name) {
  for (const auto& t : dds::all_topics()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

std::string first_difference(RecordingDecoders& decoders, const recording::MessageView& like, const recording::Bytes& recorded,
                             const recording::Bytes& answered) {
  // Decode both by the recording's schema of the answer topic, to name the field.
  try {
    const cdr::CdrDecoder& d = decoders.decoder(like);
    const auto a = d.decode(recorded), b = d.decode(answered);
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
      if (i >= a.size() || i >= b.size() || a[i].path != b[i].path) return "the fields differ in number or order";
      if (a[i].value.to_string() != b[i].value.to_string()) {
        return a[i].path + ": recorded " + a[i].value.to_string() + ", answered " + b[i].value.to_string();
      }
    }
  } catch (const std::exception& e) {
    return std::string("(cannot decode: ") + e.what() + ")";
  }
  return "the bytes differ";
}

int run_replay(const ReplayOptions& opt) {
  const bool lockstep = opt.mode == "lockstep";
  if (lockstep && opt.loops != 1) {
    throw std::invalid_argument("--loop " + std::to_string(opt.loops) +
                                ": lockstep replays once (the unit under test's state would carry over into the next pass); "
                                "use --mode scaled or fast");
  }
  recording::McapReader reader = open_recording(opt.file, "tecs replay");
  RecordingDecoders decoders(opt.file);

  // Topics: those asked (or, in lockstep, the plant's sensors and the planner's guidance; else
  // every recorded topic).
  std::set<std::string> recorded;
  for (const auto& [id, c] : reader.channels()) recorded.insert(c.topic);
  std::vector<std::string> topics = opt.topics;
  if (topics.empty()) {
    for (const auto& t : dds::all_topics()) {
      if (!recorded.count(t.name) || (lockstep && t.name == opt.answer)) continue;
      if (lockstep ? ticked_in_lockstep(t.profile) : true) topics.push_back(t.name);
    }
  }
  for (const auto& t : topics) {
    if (!find_topic(t)) throw std::invalid_argument("--topics " + t + ": not a TECS topic");
    if (!recorded.count(t)) throw std::invalid_argument("--topics " + t + ": not in " + opt.file);
    if (lockstep && t == opt.answer) {
      throw std::invalid_argument("--topics " + t + ": that is the answer lockstep waits for (the unit under test writes it)");
    }
  }

  dds::Domain domain(opt.domain, dds::load_config(opt.dds_config.empty() ? std::nullopt : std::optional<std::string>(opt.dds_config)),
                     opt.partition);
  dds::enable_write_batching();
  std::map<std::string, std::unique_ptr<dds::RawWriter>> writers;
  for (const auto& t : topics) writers[t] = std::make_unique<dds::RawWriter>(domain, *find_topic(t));
  std::unique_ptr<dds::RawReader> answers;
  std::optional<dds::WaitSet> waitset;
  std::optional<dds::RunControlWriter> run_control;
  std::unique_ptr<dds::RawWriter> scenario_writer;
  // Lockstep: the answer of tick k is stamped k (guidance, planned a tick ahead: k + 1).
  const std::int64_t answer_offset = opt.answer == "tecs/Guidance" ? 1 : 0;
  if (lockstep) {
    // In the plant's place: the scenario and the run control, before anything else, so that a
    // node configuring from them can start.
    const RecordedRun run = recorded_run(reader, decoders);
    if (run.scenario && !writers.count("tecs/Scenario")) {
      scenario_writer = std::make_unique<dds::RawWriter>(domain, *find_topic("tecs/Scenario"));
      scenario_writer->write(*run.scenario);
      scenario_writer->flush();
    }
    run_control.emplace(domain, run.ticks, run.control_period_ns, dds::TimeMode::lockstep);
    run_control->write(0, 0, dds::RunState::running);
    const dds::TopicInfo* a = find_topic(opt.answer);
    if (!a) throw std::invalid_argument("--answer " + opt.answer + ": not a TECS topic");
    answers = std::make_unique<dds::RawReader>(domain, *a, dds::RawHistory::keep_all);
    waitset.emplace(domain);
    waitset->attach(answers->handle());
  }

  // Wait for the unit under test (lockstep) or the readers asked for.
  const auto match_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt.match_timeout_s));
  for (;;) {
    std::string missing;
    if (lockstep) {
      if (answers->matched_writers() == 0) missing += " a writer of " + opt.answer;
      for (const auto& t : opt.wait_readers) {
        if (writers.count(t) && writers[t]->matched_readers() == 0) missing += " a reader of " + t;
      }
    }
    for (const auto& [t, w] : writers) {
      if (w->matched_readers() < opt.expect_readers) missing += " " + std::to_string(opt.expect_readers) + " readers of " + t;
    }
    if (missing.empty()) break;
    if (Clock::now() > match_deadline) {
      exec::log::error("not matched within {} s:{} (domain {}, partition {})", opt.match_timeout_s, missing, opt.domain, opt.partition);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  // Decoders of topics with a boolean final_tick, to know the final tick (not answered).
  auto is_final = [&](const recording::MessageView& m) {
    const cdr::StructDef& s = decoders.decoder(m).root();
    if (std::none_of(s.members.begin(), s.members.end(), [](const cdr::Member& x) { return x.name == "final_tick"; })) return false;
    std::vector<cdr::Field> f;
    decoders.decode(m, f);
    const cdr::Value* v = find_field(f, "final_tick");
    return v && v->kind == cdr::Value::Kind::boolean && v->b;
  };

  // Recorded answers by (tick, source): a run with a standby or a swap has several a tick; an
  // answer is held against the recorded one of the same source.
  std::map<std::pair<std::int64_t, std::string>, recording::Bytes> recorded_answers;
  auto source_of = [&](const recording::MessageView& like, std::span<const std::byte> bytes) -> std::string {
    std::vector<cdr::Field> f;
    try {
      f = decoders.decoder(like).decode(bytes);
    } catch (const std::exception&) {
      return "";
    }
    const cdr::Value* v = find_field(f, "source");
    return v && v->kind == cdr::Value::Kind::text ? v->s : "";
  };
  std::optional<recording::Message> answer_like;  // any recorded answer, for its channel and schema
  std::uint64_t published = 0, answered = 0, identical = 0;
  std::optional<std::string> first_mismatch;
  std::optional<std::int64_t> pending, first_tick, last_tick;
  bool pending_final = false, pending_frame = false, failed = false;
  std::set<std::string> used_topics;
  const auto t0 = Clock::now();
  std::optional<std::uint64_t> first_log_ns;

  auto flush_all = [&] {
    for (auto& [t, w] : writers) w->flush();
  };
  // Lockstep: the answer to tick k, compared with the recorded one.
  auto finish_tick = [&](std::int64_t k) {
    flush_all();
    if (pending_final || !pending_frame) return;  // nobody answers a tick without sensors
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt.answer_timeout_s));
    std::optional<recording::Bytes> got;
    while (!got) {
      answers->take([&](std::span<const std::byte> b, const dds_sample_info_t&) {
        if (!got && cdr::read_stamp(b).tick == k + answer_offset) got = recording::Bytes(b.begin(), b.end());
      });
      if (got) break;
      if (Clock::now() > deadline) {
        exec::log::error("no {} for tick {} within {} s", opt.answer, k, opt.answer_timeout_s);
        failed = true;
        return;
      }
      waitset->wait(DDS_MSECS(50));
    }
    ++answered;
    std::string answered_by;
    if (answer_like) {
      const recording::Channel& channel = reader.channels().at(answer_like->channel_id);
      const auto schema = reader.schemas().find(channel.schema_id);
      const recording::MessageView like{channel, schema == reader.schemas().end() ? nullptr : &schema->second, 0, 0, 0,
                                        answer_like->data};
      answered_by = source_of(like, *got);
    }
    const auto r = recorded_answers.find({k + answer_offset, answered_by});
    if (r != recorded_answers.end() && r->second == *got) {
      ++identical;
    } else if (!first_mismatch) {
      if (r == recorded_answers.end()) {
        first_mismatch = "tick " + std::to_string(k) + ": no recorded " + opt.answer + " to compare with";
      } else {
        const recording::Channel& ch = reader.channels().at(answer_like->channel_id);
        const auto sc = reader.schemas().find(ch.schema_id);
        const recording::MessageView like{ch, sc == reader.schemas().end() ? nullptr : &sc->second, 0, 0, 0, answer_like->data};
        first_mismatch = "tick " + std::to_string(k) + ", " + opt.answer + " " + first_difference(decoders, like, r->second, *got);
      }
    }
  };

  std::optional<recording::Issue> read_error;
  for (int loop = 0; loop < opt.loops && !failed; ++loop) {
  first_log_ns.reset();
  auto loop_start = Clock::now();
  read_error = reader.for_each_message({}, [&](const recording::MessageView& m) {
    if (failed) return;
    std::int64_t tick = 0;
    try {
      tick = cdr::read_stamp(m.data).tick;
    } catch (const cdr::DecodeError&) {
      return;  // not a stamped TECS sample
    }
    if (lockstep && m.channel.topic == opt.answer) {
      recorded_answers[{tick, source_of(m, m.data)}] = recording::Bytes(m.data.begin(), m.data.end());
      if (!answer_like) answer_like = m.to_message();
      return;
    }
    const auto w = writers.find(m.channel.topic);
    if (w == writers.end()) return;
    if ((opt.start && tick < *opt.start) || (opt.stop && tick > *opt.stop)) return;
    const dds::QosProfile profile = find_topic(m.channel.topic)->profile;
    const bool ticked = lockstep ? ticked_in_lockstep(profile) : profile == dds::QosProfile::telemetry;
    if (lockstep && ticked) {
      if (pending && tick != *pending) {
        finish_tick(*pending);
        pending_final = pending_frame = false;
        if (failed) return;
      }
      pending = tick;
      if (is_final(m)) pending_final = true;
      if (profile == dds::QosProfile::telemetry) pending_frame = true;
    } else if (opt.mode == "fast" && ticked) {
      if (pending && tick != *pending) flush_all();  // a tick's samples leave together
      pending = tick;
    }
    if (opt.mode == "scaled") {
      if (!first_log_ns) first_log_ns = m.log_time_ns;
      const double at_s = static_cast<double>(m.log_time_ns - std::min(*first_log_ns, m.log_time_ns)) * 1e-9 / opt.rate;
      std::this_thread::sleep_until(loop_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at_s)));
    }
    w->second->write(m.data);
    if (opt.mode == "scaled") w->second->flush();
    ++published;
    used_topics.insert(m.channel.topic);
    if (ticked) {
      if (!first_tick) first_tick = tick;
      last_tick = tick;
    }
  });
  flush_all();
  }
  if (lockstep && pending && !failed) finish_tick(*pending);
  flush_all();
  if (run_control) run_control->write(last_tick.value_or(0) + 1, 0, failed ? dds::RunState::failed : dds::RunState::finished);
  // Everything written reaches every reader that has matched before this process goes.
  for (const auto& [t, w] : writers) {
    if (!w->wait_for_acks(opt.match_timeout_s)) {
      exec::log::warn("{}: not every reader acknowledged within {} s", t, opt.match_timeout_s);
    }
  }
  if (read_error && reader.data_complete()) exec::log::warn("{}", read_error->to_string());
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  std::cout << "tecs replay: " << opt.file << ": " << published << " messages of " << used_topics.size() << " topics";
  if (first_tick) std::cout << ", ticks " << *first_tick << ".." << *last_tick;
  std::cout << " on DDS domain " << opt.domain << ", partition " << opt.partition << " (" << opt.mode << "), " << wall_s << " s, "
            << static_cast<std::uint64_t>(wall_s > 0 ? static_cast<double>(published) / wall_s : 0.0) << " messages/s\n";
  if (!lockstep) return 0;
  std::cout << "answers: " << answered << " " << opt.answer << ", " << identical << " identical to the recording";
  if (first_mismatch) std::cout << "; first difference: " << *first_mismatch;
  std::cout << "\n";
  return !failed && answered > 0 && identical == answered ? 0 : 1;
}

}  // namespace

CommandRunner add_replay_command(CLI::App& app) {
  auto opt = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Publish a recording's topics back on DDS (the recorded CDR bytes). Lockstep (default): the plant's\n"
      "sensors and the planner's guidance tick by tick, waiting for the unit under test's answer and comparing it\n"
      "with the recorded one.\n"
      "Exit status: 0 done (lockstep: every answer identical); 1 a different or missing answer; 2 bad input.\n"
      "Example: tecs-reel-controller SCENARIO --domain 9 --partition hil &\n"
      "         tecs replay out/crawl/recording.mcap --domain 9 --partition hil");
  cmd->add_option("file", opt->file, "MCAP recording")->required()->check(CLI::ExistingFile);
  cmd->add_option("--domain", opt->domain, "DDS domain id to publish on (1-230)")->required()->check(CLI::Range(0, 232));
  cmd->add_option("--partition", opt->partition, "DDS partition to publish in")->required();
  cmd->add_option("--dds-config", opt->dds_config, "Cyclone DDS configuration file (default: built-in, loopback only)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--mode", opt->mode, "lockstep, scaled (recorded sim time / --rate) or fast")
      ->check(CLI::IsMember({"lockstep", "scaled", "fast"}));
  cmd->add_option("--topics", opt->topics,
                  "Topics to publish (default: lockstep the sensors and the guidance, else every recorded topic)");
  cmd->add_option("--answer", opt->answer,
                  "Lockstep: the topic whose sample of tick k ends tick k (tecs/ActuatorCommand; tecs/Guidance: of tick k+1)");
  cmd->add_option("--wait-readers", opt->wait_readers, "Lockstep: topics that need a matched reader before the first tick");
  cmd->add_option("--expect-readers", opt->expect_readers, "Wait until every topic has this many matched readers (default 0)");
  cmd->add_option("--rate", opt->rate, "Scaled: sim seconds per wall second")->check(CLI::PositiveNumber);
  cmd->add_option("--loop", opt->loops, "Scaled and fast: publish the recording N times over (a soak, a dashboard)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--start", opt->start, "First tick to publish");
  cmd->add_option("--stop", opt->stop, "Last tick to publish");
  cmd->add_option("--answer-timeout", opt->answer_timeout_s, "Lockstep: seconds to wait for an answer")->check(CLI::PositiveNumber);
  cmd->add_option("--match-timeout", opt->match_timeout_s, "Seconds to wait for peers before the first sample")->check(CLI::PositiveNumber);
  return [opt] {
    try {
      return run_replay(*opt);
    } catch (const std::invalid_argument& e) {
      exec::log::error("{}", e.what());
      return 2;
    }
  };
}

}  // namespace tecs::apps
