#pragma once
// The plant's own recorder: the time master writes what it publishes and what it receives to
// the run's MCAP file, off its hot path. A RecordingSession (recording_session.hpp) in the
// plant's DDS participant, so that the plant's own samples (SensorFrame, RunControl, ...) reach
// it by DDS's local delivery, with no packet, and a command or guidance sample sent to the
// plant's participant reaches it in the same packet as the plant's own reader (one locator per
// participant). A thread of its own, at the lowest priority (nice 19) and on the CPUs asked
// for, drains the session every 10 ms and compresses the chunks; the tick never waits for it.
// What it costs the loop is in docs/tools.md (speed); a tecs-recorder process, which `tecs
// launch` starts only for a plant that is not its own, costs a packet per sample and reader.

#include <atomic>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tecs/nodes/recording_session.hpp"

namespace tecs::nodes {

struct PlantRecordingOptions {
  std::string file;        //!< the MCAP file (empty: no recording)
  RecordingChoice choice;  //!< topics, compression, decimation, how losses count
  std::vector<int> cpus;   //!< the recording thread's CPUs (empty: the plant's)
};

class PlantRecording {
 public:
  //! Opens the file and a reader of every topic recorded, before the plant waits for its peers.
  PlantRecording(const dds::Domain& domain, const PlantRecordingOptions& options);
  ~PlantRecording();

  //! The command writers ({topic, count}) its readers have not matched yet, as " T1 T2": the
  //! plant waits for them with its own peers, so that no first sample is missed.
  std::string unmatched(const std::vector<std::pair<std::string, std::uint32_t>>& waits) const { return session_.unmatched(waits); }
  //! Starts the recording thread.
  void start();
  //! After the plant's last RunControl: records until the final tick is in and the other nodes'
  //! writers are gone (at most linger_s), stops the thread, closes the file.
  RecordingResult finish(double linger_s, double wall_s);
  //! Why the recording stopped writing (a full disk: the file, the system's reason), if it did.
  //! Then the thread has asked the run to stop (exec::request_stop) and recording.mcap ends at
  //! its last whole chunk, valid (McapWriter::close).
  std::optional<std::string> failure() const;

 private:
  void run();

  RecordingSession session_;
  std::vector<int> cpus_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> failed_{false};
  std::string failure_;  //!< written by the thread before failed_ is set (release), read after (acquire)
  std::thread thread_;
  std::vector<std::string> own_topics_;
};

}  // namespace tecs::nodes
