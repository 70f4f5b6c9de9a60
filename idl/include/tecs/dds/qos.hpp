#pragma once
// The named QoS profiles of TECS, set explicitly on both ends (the library's reader and writer
// defaults differ). What each end gets, topic by topic, is the contract table: `tecs contract`
// prints it from these profiles (contract.hpp), and docs/dds.md shows it (a test holds the two
// equal). Why:
//  - telemetry, guidance, command: reliable (max blocking 1 s), automatic liveliness with a 2 s
//    lease (a dead peer shows as a liveliness change). Writers keep kWriterHistoryDepth samples
//    per instance, not 1: a reliable writer resends lost samples only from its history, and a
//    keep-last writer replaces a sample not yet acknowledged when the instance is written
//    again, so a reader that falls behind for a moment (the recorder) would lose it for good,
//    with no lost-sample status (DDS sends a GAP). Command readers keep the newest sample per
//    instance (one instance per controller); telemetry and guidance readers kTickReaderDepth:
//    guidance is planned a tick ahead, so in lockstep the loop may run a tick ahead of the
//    planner. Telemetry and guidance are transient-local (a node joining a running stack gets
//    the last kTickReaderDepth samples per instance, and with them the tick the plant waits
//    on); commands volatile.
//  - request (HandoverRequest, ManeuverRequest): as command, but read KEEP_ALL: keyless and
//    sporadic, two sent within one tick must not overwrite each other.
//  - heartbeat: best effort, KEEP_LAST 1.
//  - config: reliable, KEEP_LAST 1 per instance, transient-local (a late joiner still gets
//    the scenario, the run's state, the authority and each node's last health); liveliness
//    left at its default (automatic, infinite lease): a reader asking for a finite lease does
//    not match these writers.
// No deadline is set (never a zero deadline).

#include <dds/dds.h>

namespace tecs::dds {

enum class QosProfile { telemetry, command, request, guidance, heartbeat, config };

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
