#pragma once
// The recorder node: subscribes to every TECS topic (all_topics(): a topic added to tecs.idl and
// topics.hpp is recorded with no change here) and writes one MCAP file through a
// RecordingSession (recording_session.hpp: what is written, how losses are counted). Used by
// `tecs record` and by the tecs-recorder node, which `tecs launch` starts when the plant is not
// its own (--without plant); otherwise the plant records (plant_recording.hpp).
//
// A reliable writer resends what a reader missed from its own history (qos.hpp: writers keep
// 1000 samples per instance), and only to readers it has matched: samples written before a
// writer knew of the recorder are never sent to it. Hence the start-up order:
//   1. readers of every topic but the telemetry ones (commands, heartbeats, the scenario);
//   2. wait until the writers named by --wait-for are matched (the command sources), then a
//      short settling time (DDS says when we see a writer, not when it sees us);
//   3. readers of the telemetry topics, the time master's (SensorFrame) last. The plant starts
//      its first tick only when it has matched them (tecs-plant --expect-peers counts the
//      recorder), and the command writers answer only after that first tick.
// (A keep-last writer that overwrites a sample before the recorder acknowledged it sends DDS a
// GAP, which DDS does not count as lost: only the ticks show it.) Any loss makes the exit
// status 3 and is in the statistics file. Heartbeats (NodeStatus, best effort) are recorded as
// they come, not counted.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/recording_session.hpp"

namespace tecs::nodes {

struct RecorderOptions {
  DdsRun dds;                           //!< --domain, --partition, --dds-config
  std::string out_file;                 //!< the MCAP file
  std::string stats_file;               //!< JSON statistics; "" = beside the MCAP file, <stem>.json
  RecordingChoice choice;               //!< topics, compression, chunk size, decimation, how losses count
  std::vector<std::string> wait_for;    //!< "tecs/ActuatorCommand" or "tecs/ActuatorCommand=2": writers to match first
  std::optional<std::string> scenario;  //!< publish this scenario file on tecs/Scenario (a plant that does not; ours does)
  double match_timeout_s = 30.0;        //!< longest wait for the --wait-for writers [s]
  double settle_s = 0.1;                //!< after they match, before the telemetry readers [s]
  double linger_s = 3.0;                //!< after the final tick, record until the writers are gone, at most this long [s]
  double max_duration_s = 0.0;          //!< stop after this many wall seconds (0: no limit) [s]
  double idle_timeout_s = 60.0;         //!< no writer of the run matched within this: stop, exit 2 (0: wait on) [s]
  bool announce = false;                //!< `tecs record`: what it does and its result on stdout (a node: in its log)
  double flush_interval_s = 1.0;        //!< close a chunk at least this often (wall time) [s]
  std::vector<int> cpus;                //!< run on these CPUs only (empty: wherever the OS puts it)
};

//! Records until the final tick (and then until the telemetry and command writers are gone,
//! so that what they still resend comes in; at most linger_s), a signal, or the duration. Exit status:
//! 0 recorded with no loss; 1 error; 2 stopped by a signal (the file is complete) or no writer
//! of the run within idle_timeout_s; 3 samples lost.
int run_recorder(const RecorderOptions& options);

//! Adds the recorder's options to a CLI11 app (shared by tecs-recorder and `tecs record`); the
//! log's options are the caller's (add_log_options).
void add_recorder_options(CLI::App& app, RecorderOptions& options);

}  // namespace tecs::nodes
