#pragma once
// Every TECS topic at run time, for tools that handle all of them alike (the recorder, replay):
// its name, its IDL type name, its descriptor and QoS profile, and the IDL text they come from
// (the schema a recording stores). A topic added to tecs.idl and topics.hpp appears here.

#include <string>
#include <string_view>
#include <vector>

#include <dds/dds.h>

#include "tecs/dds/qos.hpp"

namespace tecs::dds {

struct TopicInfo {
  std::string name;       //!< "tecs/SegmentTelemetry"
  std::string type_name;  //!< "tecs::msg::SegmentTelemetry" (the IDL's scoped name)
  const dds_topic_descriptor_t* descriptor = nullptr;
  QosProfile profile = QosProfile::telemetry;
  Cadence cadence = Cadence::every_tick;
};

const std::vector<TopicInfo>& all_topics();
//! The topic of that name, or null when it is not a TECS topic.
const TopicInfo* find_topic(std::string_view name);
//! The topic of that name; throws std::invalid_argument when it is not a TECS topic.
const TopicInfo& topic_info(std::string_view name);

//! The text of idl/tecs.idl, built in.
const std::string& idl_text();

//! Offset of the TickStamp (tick, time_ns) in every TECS sample's CDR bytes: after the 4-byte
//! encapsulation header, two little- or big-endian int64 (the header says which).
inline constexpr std::size_t kStampTickOffset = 4;
inline constexpr std::size_t kStampTimeOffset = 12;

}  // namespace tecs::dds
