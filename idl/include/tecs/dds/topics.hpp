#pragma once
// The TECS topics: each generated C type (tecs.idl via idlc) with its topic name and QoS
// profile. Adding a topic is adding its struct to tecs.idl and one line to TECS_TOPICS here:
// the typed traits and the run-time registry (topic_registry.hpp: the recorder, replay) follow.

#include "tecs.h"
#include "tecs/dds/qos.hpp"

namespace tecs::dds {

template <typename T>
struct TopicTraits;

#define TECS_TOPIC(TYPE, NAME, PROFILE)                                        \
  template <>                                                                  \
  struct TopicTraits<TYPE> {                                                   \
    static const dds_topic_descriptor_t* descriptor() { return &TYPE##_desc; } \
    static constexpr const char* name = NAME;                                  \
    static constexpr QosProfile profile = PROFILE;                             \
  };

//! Every topic: X(C type, topic name, QoS profile), in the order tools list them.
#define TECS_TOPICS(X)                                                         \
  X(tecs_msg_SegmentTelemetry, "tecs/SegmentTelemetry", QosProfile::telemetry) \
  X(tecs_msg_AccelSample, "tecs/AccelSample", QosProfile::telemetry)           \
  X(tecs_msg_NavSample, "tecs/NavSample", QosProfile::telemetry)               \
  X(tecs_msg_SensorFrame, "tecs/SensorFrame", QosProfile::telemetry)           \
  X(tecs_msg_Guidance, "tecs/Guidance", QosProfile::guidance)                  \
  X(tecs_msg_ActuatorCommand, "tecs/ActuatorCommand", QosProfile::command)     \
  X(tecs_msg_ManeuverRequest, "tecs/ManeuverRequest", QosProfile::command)     \
  X(tecs_msg_HandoverRequest, "tecs/HandoverRequest", QosProfile::command)     \
  X(tecs_msg_ControlAuthority, "tecs/ControlAuthority", QosProfile::config)    \
  X(tecs_msg_RunControl, "tecs/RunControl", QosProfile::config)                \
  X(tecs_msg_RateGroupHealth, "tecs/RateGroupHealth", QosProfile::config)      \
  X(tecs_msg_NodeStatus, "tecs/NodeStatus", QosProfile::heartbeat)             \
  X(tecs_msg_ScenarioText, "tecs/Scenario", QosProfile::config)

TECS_TOPICS(TECS_TOPIC)

#undef TECS_TOPIC

}  // namespace tecs::dds
