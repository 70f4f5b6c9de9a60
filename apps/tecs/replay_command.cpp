// `tecs replay FILE --domain D --partition P`: publishes recorded topics back on DDS, each
// sample's CDR bytes as recorded (dds_writecdr), on a domain and partition of the user's choice
// (a run of its own: the built-in loopback configuration unless --dds-config).
//
//   --mode lockstep (default): the plant's sensors and the planner's guidance (or --topics),
//       tick by tick: every sample of tick k, then wait for the unit under test's answer of tick
//       k (--answer tecs/ActuatorCommand, stamp.tick == k; for --answer tecs/Guidance, planned a
//       tick ahead, stamp.tick == k + 1) before tick k+1. Only ticks with a sensor frame are
//       answered, and not the final state's (tick N of a run of N ticks). Each answer is compared, byte for byte, with the recorded one: replaying a
//       recording of the same controller into a tecs-reel-controller node gives identical
//       answers — the hardware-in-the-loop check of docs/dds.md. Replay stands in for the
//       plant's run control: it publishes the recorded tecs/Scenario and a tecs/RunControl
//       (running, lockstep) before the first tick, and the end of the run after the last. Before
//       the first tick it waits for the answer's writer and for readers of --wait-readers
//       (default the sensor frame, which the nodes read).
//   --mode scaled: every sample at its recorded sim time, scaled by --rate (1 = real time).
//   --mode fast: as fast as DDS takes them (throughput).
// --start/--stop select ticks (by each sample's TickStamp); --topics the topics.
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
#include "tecs/core/run_result.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"
#include "tecs/dds/raw_endpoints.hpp"
#include "tecs/dds/topic_registry.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/stand_in_plant.hpp"

namespace tecs::apps {

namespace {

//! How replay paces what it publishes.
enum class ReplayMode { lockstep, scaled, fast };
const std::map<std::string, ReplayMode> kReplayModes = {
    {"lockstep", ReplayMode::lockstep}, {"scaled", ReplayMode::scaled}, {"fast", ReplayMode::fast}};
std::string to_string(ReplayMode m) {
  for (const auto& [name, mode] : kReplayModes) {
    if (mode == m) return name;
  }
  return "?";
}

struct ReplayOptions {
  std::string file;
  nodes::DdsRun dds;
  ReplayMode mode = ReplayMode::lockstep;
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

// The topics replay publishes: those asked (or, in lockstep, the plant's sensors and the
// planner's guidance; else every recorded topic). Throws std::invalid_argument naming a topic
// that is not a TECS topic, not in the file, or the answer itself.
std::vector<std::string> replayed_topics(const ReplayOptions& opt, const recording::McapReader& reader) {
  const bool lockstep = opt.mode == ReplayMode::lockstep;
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
    if (!dds::find_topic(t)) throw std::invalid_argument("--topics " + t + ": not a TECS topic");
    if (!recorded.count(t)) throw std::invalid_argument("--topics " + t + ": not in " + opt.file);
    if (lockstep && t == opt.answer) {
      throw std::invalid_argument("--topics " + t + ": that is the answer lockstep waits for (the unit under test writes it)");
    }
  }
  return topics;
}

// One replay: its DDS endpoints, the recorded answers, and what it counted.
class Replay {
 public:
  Replay(const ReplayOptions& opt, recording::McapReader& reader)
      : opt_(opt),
        lockstep_(opt.mode == ReplayMode::lockstep),
        reader_(reader),
        decoders_(opt.file),
        domain_(nodes::join_run(opt.dds)),
        answer_offset_(opt.answer == "tecs/Guidance" ? 1 : 0) {  // the answer of tick k is stamped k (guidance: k + 1)
    dds::enable_write_batching();
    for (const auto& t : replayed_topics(opt, reader)) writers_[t] = std::make_unique<dds::RawWriter>(domain_, *dds::find_topic(t));
    if (lockstep_) stand_in_for_the_plant();
  }

  //! Until the unit under test (lockstep) or the readers asked for are matched; false on timeout.
  bool wait_for_peers() {
    const std::string waiting = unmatched();
    if (!waiting.empty()) {
      exec::say("tecs replay: waiting up to {} s (--match-timeout) for{} on DDS domain {}, partition {}", opt_.match_timeout_s, waiting,
                opt_.dds.domain, opt_.dds.partition);
    }
    if (nodes::wait_for_peers([&] { return unmatched(); }, opt_.match_timeout_s, std::chrono::milliseconds(5)) ==
        nodes::PeerWait::matched) {
      return true;
    }
    exec::say("tecs replay: not matched within {} s:{} (DDS domain {}, partition {}): nothing replayed", opt_.match_timeout_s, unmatched(),
              opt_.dds.domain, opt_.dds.partition);
    return false;
  }

  //! Publishes the recording --loop times (lockstep: once, tick by tick, each answer compared).
  void publish() {
    exec::say("tecs replay: {}: publishing {} topics on DDS domain {}, partition {} ({}{})", opt_.file, writers_.size(), opt_.dds.domain,
              opt_.dds.partition, to_string(opt_.mode),
              opt_.mode == ReplayMode::scaled     ? fmt::format(", --rate {} sim s a wall s", opt_.rate)
              : opt_.mode == ReplayMode::lockstep ? ", tick by tick, each answer compared"
                                                  : ", as fast as the readers take it");
    t0_ = Clock::now();
    for (int loop = 0; loop < opt_.loops && !failed_; ++loop) {
      first_log_ns_.reset();
      loop_start_ = Clock::now();
      read_error_ = reader_.for_each_message({}, [&](const recording::MessageView& m) { publish_one(m); });
      flush_all();
    }
    if (lockstep_ && pending_ && !failed_) finish_tick(*pending_);
    flush_all();
    if (plant_) plant_->finish(last_tick_.value_or(0) + 1, failed_);
    // Everything written reaches every reader that has matched before this process goes.
    for (const auto& [t, w] : writers_) {
      if (!w->wait_for_acks(opt_.match_timeout_s))
        exec::log::warn("{}: not every reader acknowledged within {} s", t, opt_.match_timeout_s);
    }
    if (read_error_ && reader_.data_complete()) exec::log::warn("{}", read_error_->to_string());
  }

  //! The result on stdout; the exit status.
  int report() const {
    const double wall_s = std::chrono::duration<double>(Clock::now() - t0_).count();
    std::cout << "tecs replay: " << opt_.file << ": " << published_ << " messages of " << used_topics_.size() << " topics";
    if (first_tick_) std::cout << ", ticks " << *first_tick_ << ".." << *last_tick_;
    std::cout << " on DDS domain " << opt_.dds.domain << ", partition " << opt_.dds.partition << " (" << to_string(opt_.mode) << "), "
              << wall_s << " s, " << static_cast<std::uint64_t>(wall_s > 0 ? static_cast<double>(published_) / wall_s : 0.0)
              << " messages/s\n";
    if (!lockstep_) return 0;
    std::cout << "answers: " << answered_ << " " << opt_.answer << ", " << identical_ << " identical to the recording";
    if (first_mismatch_) std::cout << "; first difference: " << *first_mismatch_;
    std::cout << "\n";
    return !failed_ && answered_ > 0 && identical_ == answered_ ? 0 : 1;
  }

 private:
  // In the plant's place: the scenario and the run control, before anything else, so that a
  // node configuring from them can start; and a reader of the answers.
  void stand_in_for_the_plant() {
    const RecordedRun run = recorded_run(reader_, decoders_);
    plant_.emplace(domain_, run.ticks, run.control_period_ns);
    if (run.scenario && !writers_.count("tecs/Scenario")) plant_->publish_scenario(*run.scenario);
    run_ticks_ = run.ticks;
    plant_->start();
    const dds::TopicInfo* a = dds::find_topic(opt_.answer);
    if (!a) throw std::invalid_argument("--answer " + opt_.answer + ": not a TECS topic");
    answers_ = std::make_unique<dds::RawReader>(domain_, *a, dds::RawHistory::keep_all);
  }

  std::string unmatched() {
    std::string missing;
    if (lockstep_) {
      if (answers_->matched_writers() == 0) missing += " a writer of " + opt_.answer;
      for (const auto& t : opt_.wait_readers) {
        if (writers_.count(t) && writers_[t]->matched_readers() == 0) missing += " a reader of " + t;
      }
    }
    for (const auto& [t, w] : writers_) {
      if (w->matched_readers() < opt_.expect_readers) missing += " " + std::to_string(opt_.expect_readers) + " readers of " + t;
    }
    return missing;
  }

  // Whether a sample is the run's last (a boolean final_tick member set: not answered).
  bool is_final(const recording::MessageView& m) {
    const cdr::StructDef& s = decoders_.decoder(m).root();
    if (std::none_of(s.members.begin(), s.members.end(), [](const cdr::Member& x) { return x.name == "final_tick"; })) return false;
    std::vector<cdr::Field> f;
    decoders_.decode(m, f);
    const cdr::Value* v = find_field(f, "final_tick");
    return v && v->kind == cdr::Value::Kind::boolean && v->b;
  }

  // The source an answer names (recorded answers are kept by tick and source: a run with a
  // standby or a swap has several a tick).
  std::string source_of(const recording::MessageView& like, std::span<const std::byte> bytes) {
    std::vector<cdr::Field> f;
    try {
      f = decoders_.decoder(like).decode(bytes);
    } catch (const std::exception&) {
      return "";
    }
    const cdr::Value* v = find_field(f, "source");
    return v && v->kind == cdr::Value::Kind::text ? v->s : "";
  }

  // A view of the recorded answer's channel and schema, to decode an answer by.
  recording::MessageView answer_view() const {
    const recording::Channel& channel = reader_.channels().at(answer_like_->channel_id);
    const auto schema = reader_.schemas().find(channel.schema_id);
    return {channel, schema == reader_.schemas().end() ? nullptr : &schema->second, 0, 0, 0, answer_like_->data};
  }

  void flush_all() {
    for (auto& [t, w] : writers_) w->flush();
  }

  // Lockstep: the answer to tick k, compared with the recorded one.
  void finish_tick(std::int64_t k) {
    flush_all();
    if (pending_final_ || !pending_frame_) return;  // nobody answers a tick without sensors
    if (run_ticks_ > 0 && k >= run_ticks_) return;  // nor the final state's frame (tick N)
    std::optional<recording::Bytes> got;
    const bool in = plant_->await_answer(
        [&] {
          answers_->take([&](std::span<const std::byte> b, const dds_sample_info_t&) {
            if (!got && cdr::read_stamp(b).tick == k + answer_offset_) got = recording::Bytes(b.begin(), b.end());
          });
          return got.has_value();
        },
        opt_.answer_timeout_s);
    if (!in) {
      exec::log::error("no {} for tick {} within {} s", opt_.answer, k, opt_.answer_timeout_s);
      failed_ = true;
      return;
    }
    ++answered_;
    const std::string answered_by = answer_like_ ? source_of(answer_view(), *got) : std::string();
    const auto r = recorded_answers_.find({k + answer_offset_, answered_by});
    if (r != recorded_answers_.end() && r->second == *got) {
      ++identical_;
    } else if (!first_mismatch_) {
      first_mismatch_ = r == recorded_answers_.end() ? "tick " + std::to_string(k) + ": no recorded " + opt_.answer + " to compare with"
                                                     : "tick " + std::to_string(k) + ", " + opt_.answer + " " +
                                                           first_difference(decoders_, answer_view(), r->second, *got);
    }
  }

  void publish_one(const recording::MessageView& m) {
    if (failed_) return;
    std::int64_t tick = 0;
    try {
      tick = cdr::read_stamp(m.data).tick;
    } catch (const cdr::DecodeError&) {
      return;  // not a stamped TECS sample
    }
    if (lockstep_ && m.channel.topic == opt_.answer) {
      recorded_answers_[{tick, source_of(m, m.data)}] = recording::Bytes(m.data.begin(), m.data.end());
      if (!answer_like_) answer_like_ = m.to_message();
      return;
    }
    const auto w = writers_.find(m.channel.topic);
    if (w == writers_.end()) return;
    if ((opt_.start && tick < *opt_.start) || (opt_.stop && tick > *opt_.stop)) return;
    const dds::QosProfile profile = dds::find_topic(m.channel.topic)->profile;
    const bool ticked = lockstep_ ? ticked_in_lockstep(profile) : profile == dds::QosProfile::telemetry;
    if (lockstep_ && ticked) {
      if (pending_ && tick != *pending_) {
        finish_tick(*pending_);
        pending_final_ = pending_frame_ = false;
        if (failed_) return;
      }
      pending_ = tick;
      if (is_final(m)) pending_final_ = true;
      if (profile == dds::QosProfile::telemetry) pending_frame_ = true;
    } else if (opt_.mode == ReplayMode::fast && ticked) {
      if (pending_ && tick != *pending_) flush_all();  // a tick's samples leave together
      pending_ = tick;
    }
    if (opt_.mode == ReplayMode::scaled) {
      if (!first_log_ns_) first_log_ns_ = m.log_time_ns;
      const double at_s = static_cast<double>(m.log_time_ns - std::min(*first_log_ns_, m.log_time_ns)) * 1e-9 / opt_.rate;
      std::this_thread::sleep_until(loop_start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at_s)));
    }
    w->second->write(m.data);
    if (opt_.mode == ReplayMode::scaled) w->second->flush();
    ++published_;
    used_topics_.insert(m.channel.topic);
    if (ticked) {
      if (!first_tick_) first_tick_ = tick;
      last_tick_ = tick;
    }
  }

  const ReplayOptions& opt_;
  const bool lockstep_;
  recording::McapReader& reader_;
  RecordingDecoders decoders_;
  dds::Domain domain_;
  const std::int64_t answer_offset_;
  std::int64_t run_ticks_ = 0;  // the recorded run's ticks (0: unknown)
  std::map<std::string, std::unique_ptr<dds::RawWriter>> writers_;
  std::unique_ptr<dds::RawReader> answers_;
  std::optional<nodes::StandInPlant> plant_;  // lockstep: in the plant's place
  std::map<std::pair<std::int64_t, std::string>, recording::Bytes> recorded_answers_;
  std::optional<recording::Message> answer_like_;  // any recorded answer, for its channel and schema
  std::uint64_t published_ = 0, answered_ = 0, identical_ = 0;
  std::optional<std::string> first_mismatch_;
  std::optional<std::int64_t> pending_, first_tick_, last_tick_;
  bool pending_final_ = false, pending_frame_ = false, failed_ = false;
  std::set<std::string> used_topics_;
  Clock::time_point t0_, loop_start_;
  std::optional<std::uint64_t> first_log_ns_;
  std::optional<recording::Issue> read_error_;
};

int run_replay(const ReplayOptions& opt) {
  if (opt.mode == ReplayMode::lockstep && opt.loops != 1) {
    throw std::invalid_argument("--loop " + std::to_string(opt.loops) +
                                ": lockstep replays once (the unit under test's state would carry over into the next pass); "
                                "use --mode scaled or fast");
  }
  recording::McapReader reader = open_recording(opt.file, "tecs replay");
  Replay replay(opt, reader);
  if (!replay.wait_for_peers()) return core::exit_code(core::ExitStatus::bad_input);
  replay.publish();
  return replay.report();
}

}  // namespace

CommandRunner add_replay_command(CLI::App& app) {
  auto opt = std::make_shared<ReplayOptions>();
  auto* cmd =
      app.add_subcommand("replay",
                         "Publish a recording's topics back on DDS (the recorded CDR bytes). Lockstep (default): the plant's\n"
                         "sensors and the planner's guidance tick by tick, waiting for the unit under test's answer and comparing it\n"
                         "with the recorded one.\n"
                         "Exit status: 0 done (lockstep: every answer identical); 1 a different or missing answer; 2 bad input,\n"
                         "or the unit under test not matched within --match-timeout.\n"
                         "Example: tecs-reel-controller SCENARIO --domain 9 --partition hil &\n"
                         "         tecs replay out/crawl/recording.mcap --domain 9 --partition hil");
  cmd->add_option("file", opt->file, "MCAP recording")->required()->check(CLI::ExistingFile);
  nodes::add_dds_options(*cmd, opt->dds, "replay", "to publish on");
  cmd->add_option_function<std::string>(
         "--mode", [opt](const std::string& m) { opt->mode = kReplayModes.at(m); }, "lockstep, scaled (recorded sim time / --rate) or fast")
      ->check(CLI::IsMember({"lockstep", "scaled", "fast"}));
  cmd->add_option("--topics", opt->topics, "Topics to publish (default: lockstep the sensors and the guidance, else every recorded topic)");
  cmd->add_option("--answer", opt->answer,
                  "Lockstep: the topic whose sample of tick k ends tick k (tecs/ActuatorCommand; tecs/Guidance: of tick k+1)");
  cmd->add_option("--wait-readers", opt->wait_readers, "Lockstep: topics that need a matched reader before the first tick");
  cmd->add_option("--expect-readers", opt->expect_readers, "Wait until every topic has this many matched readers (default 0)");
  cmd->add_option("--rate", opt->rate, "Scaled: sim seconds per wall second (1: real time)")
      ->check(nodes::positive_number())
      ->capture_default_str();
  cmd->add_option("--loop", opt->loops, "Scaled and fast: publish the recording N times over (a soak, a dashboard)")
      ->check(nodes::positive_number());
  cmd->add_option("--start", opt->start, "First tick to publish");
  cmd->add_option("--stop", opt->stop, "Last tick to publish");
  cmd->add_option("--answer-timeout", opt->answer_timeout_s, "Lockstep: seconds to wait for an answer")->check(nodes::positive_number());
  cmd->add_option("--match-timeout", opt->match_timeout_s, "Seconds to wait for peers before the first sample")
      ->check(nodes::positive_number());
  return [opt] { return run_replay(*opt); };
}

}  // namespace tecs::apps
