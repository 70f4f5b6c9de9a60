#pragma once
// The named QoS profiles of TECS, set explicitly on both ends (the library's reader and writer
// defaults differ):
//  - telemetry, command: reliable (max blocking 1 s), KEEP_LAST 1 per instance, automatic
//    liveliness with a 2 s lease (a dead peer shows as a liveliness change). Commands are
//    volatile; telemetry and guidance transient-local: a node that joins a running stack (one
//    swapped in, a standby, a respawned node) gets the writers' recent history (up to
//    kWriterHistoryDepth samples), and with it the tick the plant is waiting on.
//    Writers keep the last kWriterHistoryDepth samples per instance instead of 1: a reliable
//    writer resends lost samples only from its history, and a keep-last writer replaces a
//    sample not yet acknowledged when the instance is written again. A reader that falls behind
//    for a moment (the recorder, or one that learns of the writer a little after the writer
//    learned of it, at start-up) would lose that sample for good, with no lost-sample status
//    (DDS sends a GAP). Readers still keep only the newest sample: nodes want the latest tick.
//  - telemetry and guidance readers keep the last kTickReaderDepth samples, not 1: guidance is
//    planned a tick ahead, so in lockstep the loop may run a tick ahead of the planner (the
//    sensors of tick k+1 can come before the planner has taken those of tick k), and the
//    guidance of tick k+1 may come before the reel controller has taken the one of tick k.
//    A node still takes the newest it needs (exec/tick_slot.hpp).
//  - heartbeat: best effort, KEEP_LAST 1.
//  - config: reliable, KEEP_LAST 1 per instance, transient-local (a late joiner still gets
//    the scenario, the run's state and each node's last health).
// No deadline is set (never a zero deadline).

#include <dds/dds.h>

namespace tecs::dds {

enum class QosProfile { telemetry, command, guidance, heartbeat, config };

//! How often a topic's samples come (topics.hpp): every tick of the run (a missing tick is a
//! lost sample: the recorder counts it), or now and then (requests, run control, health,
//! heartbeats: their ticks say when, not how many).
enum class Cadence { every_tick, sporadic };

//! Which end the QoS is for (they differ only in the writers' history depth).
enum class Endpoint { reader, writer };

//! Samples per instance a telemetry or command writer keeps for resending: 1 s at 1 kHz.
inline constexpr int kWriterHistoryDepth = 1000;
//! Sensor-frame and guidance samples a reader keeps (the tick's and the next one's, with room).
inline constexpr int kTickReaderDepth = 4;

//! Owns a dds_qos_t.
class Qos {
 public:
  explicit Qos(QosProfile profile, Endpoint end = Endpoint::reader);
  ~Qos() { dds_delete_qos(qos_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }
  //! Adds a partition (each run has its own).
  void set_partition(const char* partition);

 private:
  dds_qos_t* qos_;
};

//! Liveliness lease of telemetry and command writers [ns].
inline constexpr dds_duration_t kLivelinessLease = DDS_SECS(2);

}  // namespace tecs::dds
