#include "tecs/dds/qos.hpp"

namespace tecs::dds {

Qos::Qos(QosProfile profile, Endpoint end) : qos_(dds_create_qos()) {
  switch (profile) {
    case QosProfile::telemetry:
    case QosProfile::command:
    case QosProfile::request:
    case QosProfile::guidance: {
      const bool commanding = profile == QosProfile::command || profile == QosProfile::request;
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      if (end == Endpoint::writer)
        dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, kWriterHistoryDepth);
      else if (profile == QosProfile::request)
        dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, 0);  // two requests in one tick: both kept
      else
        dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, commanding ? 1 : kTickReaderDepth);
      // Sensors and guidance: a node that joins a run (a controller swapped in, a standby, a
      // respawned node) gets the writer's recent history, and with it the tick the plant waits on.
      dds_qset_durability(qos_, commanding ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
      // How much of that history: Cyclone keeps the durability service's depth per instance for
      // a reader that matches late (default 1: the last sample only). A planner plans a tick
      // ahead, so one that matches after the plant's first tick needs the frame before the last
      // (frame 0 to plan the guidance of tick 1, which the plant waits on at tick 1): keep as
      // many as a tick reader holds. (A peer joining as the run starts, e.g. tecs swap's
      // controller, can fill the plant's count of frame readers before the planner has matched:
      // with depth 1 the planner then never saw frame 0, and the loop stopped at tick 1.)
      if (!commanding) {
        dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, kTickReaderDepth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                    DDS_LENGTH_UNLIMITED);
      }
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, kLivelinessLease);
      break;
    }
    case QosProfile::heartbeat:
      dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
      break;
    case QosProfile::config:
      dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
}

void Qos::set_partition(const char* partition) { dds_qset_partition1(qos_, partition); }

}  // namespace tecs::dds
