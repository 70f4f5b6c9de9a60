#pragma once
// The contract a foreign endpoint must match, read back from the QoS the project's own readers
// and writers are made with (qos.hpp), topic by topic (topics.hpp): what docs/dds.md shows as
// its contract table (`tecs contract` prints it; a test holds the document to it, so it cannot
// go stale). A policy this project does not set is reported as the DDS default it then has.

#include <cstdint>
#include <string>

#include <dds/dds.h>

#include "tecs/dds/qos.hpp"

namespace tecs::dds {

//! The policies of one end that decide matching (reliability, durability, liveliness,
//! deadline: requested against offered) and what it keeps (history, resource limits).
struct EndpointQos {
  dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
  dds_duration_t max_blocking_ns = 0;
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
  std::int32_t durability_service_depth = 1;  //!< transient-local: samples per instance kept for a late reader
  dds_history_kind_t history = DDS_HISTORY_KEEP_LAST;
  std::int32_t depth = 1;
  dds_liveliness_kind_t liveliness = DDS_LIVELINESS_AUTOMATIC;
  dds_duration_t lease_ns = DDS_INFINITY;
  dds_duration_t deadline_ns = DDS_INFINITY;
  std::int32_t max_samples = DDS_LENGTH_UNLIMITED, max_instances = DDS_LENGTH_UNLIMITED, max_samples_per_instance = DDS_LENGTH_UNLIMITED;
  bool operator==(const EndpointQos&) const = default;
};

//! The QoS of this end of a profile, as the project makes it.
EndpointQos endpoint_qos(QosProfile profile, Endpoint end);
//! The same read from any QoS of that end (an entity's, dds_get_qos): what it sets, else the
//! DDS default.
EndpointQos read_qos(const dds_qos_t* qos, Endpoint end);

//! The contract table (Markdown): one row per topic, in topics.hpp's order.
std::string contract_table();

}  // namespace tecs::dds
