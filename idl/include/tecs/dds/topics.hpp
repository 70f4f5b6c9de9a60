#pragma once
// The TECS topics: each generated C type (tecs.idl via idlc) with its topic name, QoS profile
// and cadence. Adding a topic is adding its struct to tecs.idl and one line to TECS_TOPICS here:
// the typed traits and the run-time registry (topic_registry.hpp: the recorder, replay) follow.

#include "tecs.h"
#include "tecs/dds/qos.hpp"

namespace tecs::dds {

template <typename T>
struct TopicTraits;

#define TECS_TOPIC(TYPE, NAME, PROFILE, CADENCE)                               \
  template <>                                                                  \
  struct TopicTraits<TYPE> {                                                   \
    static const dds_topic_descriptor_t* descriptor() { return &TYPE##_desc; } \
    static constexpr const char* name = NAME;                                  \
    static constexpr QosProfile profile = PROFILE;                             \
    static constexpr Cadence cadence = CADENCE;                                \
  };

//! Every topic: X(C type, topic name, QoS profile, cadence), in the order tools list them.
#define TECS_TOPICS(X)                                                                              \
  X(tecs_msg_SegmentTelemetry, "tecs/SegmentTelemetry", QosProfile::telemetry, Cadence::every_tick) \
  X(tecs_msg_AccelSample, "tecs/AccelSample", QosProfile::telemetry, Cadence::every_tick)           \
  X(tecs_msg_NavSample, "tecs/NavSample", QosProfile::telemetry, Cadence::every_tick)               \
  X(tecs_msg_SensorFrame, "tecs/SensorFrame", QosProfile::telemetry, Cadence::every_tick)           \
  X(tecs_msg_Guidance, "tecs/Guidance", QosProfile::guidance, Cadence::every_tick)                  \
  X(tecs_msg_ActuatorCommand, "tecs/ActuatorCommand", QosProfile::command, Cadence::every_tick)     \
  X(tecs_msg_ManeuverRequest, "tecs/ManeuverRequest", QosProfile::request, Cadence::sporadic)       \
  X(tecs_msg_HandoverRequest, "tecs/HandoverRequest", QosProfile::request, Cadence::sporadic)       \
  X(tecs_msg_ControlAuthority, "tecs/ControlAuthority", QosProfile::config, Cadence::sporadic)      \
  X(tecs_msg_RunControl, "tecs/RunControl", QosProfile::config, Cadence::sporadic)                  \
  X(tecs_msg_RateGroupHealth, "tecs/RateGroupHealth", QosProfile::config, Cadence::sporadic)        \
  X(tecs_msg_NodeStatus, "tecs/NodeStatus", QosProfile::heartbeat, Cadence::sporadic)               \
  X(tecs_msg_ScenarioText, "tecs/Scenario", QosProfile::config, Cadence::sporadic)

TECS_TOPICS(TECS_TOPIC)

#undef TECS_TOPIC

}  // namespace tecs::dds
