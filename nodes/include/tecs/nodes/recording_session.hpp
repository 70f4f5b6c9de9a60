#pragma once
// One recording of a run's DDS topics into an MCAP file, and its account of what was lost:
// what the tecs-recorder node (recorder.hpp) and the plant's own recorder (plant_recording.hpp)
// share. Per topic a schema (encoding omgidl, name the IDL type, data the whole tecs.idl) and
// a channel (encoding cdr); per sample its CDR bytes as DDS carried them (dds_takecdr), logged
// at the sim time of its Stamp, with a per-channel sequence number.
//
// Readers are reliable (best effort only where the writer offers no more: NodeStatus) with
// KEEP_ALL history and unlimited resources, so nothing that arrived is overwritten before it is
// taken; the session is drained every few milliseconds, never woken per sample.
// Losses are counted, never assumed away: DDS's sample-lost and sample-rejected counts per
// reader, and ticks missing per instance (instances told apart by their @key values, read
// through the schema once per DDS instance handle). Telemetry: the time master writes every instance every tick, so any tick
// missing between an instance's first sample (or first_tick) and the last telemetry tick is
// lost. Commands: answered every tick in lockstep only (in real time a late node skips ticks),
// so their missing ticks count as lost with commands_every_tick and are reported otherwise
// (guidance, planned a tick ahead, from the run's second tick on).
// Decimation (record_every N > 1): of the per-tick topics (telemetry, commands, guidance) only
// the samples of ticks that are multiples of N are written, and losses are counted on those
// ticks; every other topic is written whole. The channel's metadata says so (`tecs.record_every`).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tecs/dds/domain.hpp"

namespace tecs::nodes {

//! What a recording keeps, and how it counts.
struct RecordingChoice {
  std::vector<std::string> topics;   //!< topic names to record; empty: every TECS topic
  std::string compression = "zstd";  //!< zstd, lz4 or none
  std::uint64_t chunk_size_bytes = 1024 * 1024ULL;
  std::int64_t record_every = 1;           //!< per-tick topics: only ticks that are multiples of this
  std::optional<std::int64_t> first_tick;  //!< the run's first tick, when known (a launch: 0): earlier ones missing are lost
  bool commands_every_tick = false;        //!< lockstep: every tick has its commands (missing ones are lost)
  bool stop_on_final_tick = true;          //!< final_seen() after a sample whose `final_tick` member is true
};

//! The session's result, as written to its statistics file.
struct RecordingResult {
  std::uint64_t messages = 0;
  std::uint64_t lost = 0;
  std::uint64_t file_bytes = 0;
  std::optional<std::string> write_error;  //!< the file could not be written to its end (a full disk): why
};

class RecordingSession {
 public:
  //! Opens the MCAP file (its folder is created) and checks the topics named. Throws
  //! std::runtime_error naming a topic that does not exist.
  RecordingSession(const dds::Domain& domain, const std::filesystem::path& file, const RecordingChoice& choice);
  ~RecordingSession();
  RecordingSession(const RecordingSession&) = delete;
  RecordingSession& operator=(const RecordingSession&) = delete;

  //! Opens the readers of every topic recorded but the telemetry ones (telemetry = false), or
  //! of the telemetry ones, the time master's (SensorFrame) last (telemetry = true).
  void open_readers(bool telemetry);
  //! The topics of `waits` ({topic, writers}) whose readers have fewer matched writers, as " T1 T2".
  std::string unmatched(const std::vector<std::pair<std::string, std::uint32_t>>& waits) const;
  //! Takes and writes everything that has arrived; returns how many samples.
  std::size_t drain();
  //! Whether a sample with `final_tick` true has been recorded (stop_on_final_tick).
  bool final_seen() const;
  //! Whether any writer of a per-tick topic not in `own` (topics this process writes) is still matched.
  bool writers_left(const std::set<std::string>& own) const;
  //! Closes the current chunk, so that what is recorded is in the file.
  void flush();
  //! Closes the file now: after a write that failed (a full disk), cut at its last whole chunk
  //! and ended valid, freeing what the failed chunk took. finish() then writes the account.
  void close_after_failure();
  //! Counts losses, closes the file and writes the statistics JSON (`stats_file`, or beside the
  //! file as <stem>.json), logging each loss; `stopped_by` goes into the statistics.
  RecordingResult finish(const std::string& stopped_by, double wall_s, const std::string& stats_file);

  const std::filesystem::path& file() const;
  std::size_t topic_count() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

//! The recording's pace, written once for the plant's recording thread and the recorder node:
//! every 10 ms the session is drained, and at least every flush interval a chunk is closed.
class RecordingPump {
 public:
  explicit RecordingPump(RecordingSession& session, double flush_interval_s = 1.0)
      : session_(session),
        flush_interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(flush_interval_s))),
        last_flush_(std::chrono::steady_clock::now()) {}
  //! Sleeps one drain period, drains, and flushes when the interval has passed.
  void beat();
  static constexpr std::chrono::milliseconds kDrainPeriod{10};

 private:
  RecordingSession& session_;
  std::chrono::steady_clock::duration flush_interval_;
  std::chrono::steady_clock::time_point last_flush_;
};

//! "--wait-for TOPIC[=N]" into {TOPIC, N}; throws std::runtime_error on a bad count.
std::pair<std::string, std::uint32_t> parse_wait_for(const std::string& text);

}  // namespace tecs::nodes
