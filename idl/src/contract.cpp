#include "tecs/dds/contract.hpp"

#include <fmt/format.h>

#include "tecs/dds/topic_registry.hpp"

namespace tecs::dds {

namespace {

// The DDS defaults (DDS 1.4, 2.2.3) of what a QoS leaves unset, per end.
EndpointQos defaults_of(Endpoint end) {
  EndpointQos q;
  if (end == Endpoint::writer) {
    q.reliability = DDS_RELIABILITY_RELIABLE;
    q.max_blocking_ns = DDS_MSECS(100);
  }
  return q;
}

std::string seconds(dds_duration_t ns) {
  if (ns == DDS_INFINITY) return "infinite";
  return fmt::format("{:g} s", static_cast<double>(ns) * 1e-9);
}

std::string reliability_of(const EndpointQos& q) {
  return q.reliability == DDS_RELIABILITY_RELIABLE ? "reliable (max blocking " + seconds(q.max_blocking_ns) + ")" : "best effort";
}

std::string durability_of(const EndpointQos& q) {
  switch (q.durability) {
    case DDS_DURABILITY_VOLATILE:
      return "volatile";
    case DDS_DURABILITY_TRANSIENT_LOCAL:
      return fmt::format("transient-local (a late reader gets the last {} per instance)", q.durability_service_depth);
    default:
      return "transient or persistent";
  }
}

std::string history_of(const EndpointQos& q) {
  return q.history == DDS_HISTORY_KEEP_ALL ? "keep all" : fmt::format("keep last {}", q.depth);
}

std::string liveliness_of(const EndpointQos& q) {
  const char* kind = q.liveliness == DDS_LIVELINESS_AUTOMATIC ? "automatic" : "manual";
  return fmt::format("{}, lease {}", kind, seconds(q.lease_ns));
}

std::string limits_of(const EndpointQos& q) {
  const auto n = [](std::int32_t v) { return v == DDS_LENGTH_UNLIMITED ? std::string("unlimited") : std::to_string(v); };
  if (q.max_samples == DDS_LENGTH_UNLIMITED && q.max_instances == DDS_LENGTH_UNLIMITED &&
      q.max_samples_per_instance == DDS_LENGTH_UNLIMITED)
    return "unlimited";
  return "samples " + n(q.max_samples) + ", instances " + n(q.max_instances) + ", per instance " + n(q.max_samples_per_instance);
}

std::string keys_of(const dds_topic_descriptor_t& d) {
  if (d.m_nkeys == 0) return "none (one instance)";
  std::string keys;
  for (std::uint32_t i = 0; i < d.m_nkeys; ++i) keys += (i ? ", `" : "`") + std::string(d.m_keys[i].m_name) + "`";
  return keys;
}

// "x" when both ends say the same, else "writer x, reader y".
std::string both(const std::string& writer, const std::string& reader) {
  return writer == reader ? writer : "writer " + writer + "; reader " + reader;
}

}  // namespace

EndpointQos endpoint_qos(QosProfile profile, Endpoint end) {
  const Qos made(profile, end);
  return read_qos(made.get(), end);
}

EndpointQos read_qos(const dds_qos_t* qos, Endpoint end) {
  EndpointQos q = defaults_of(end);
  dds_qget_reliability(qos, &q.reliability, &q.max_blocking_ns);
  dds_qget_durability(qos, &q.durability);
  dds_duration_t cleanup = 0;
  dds_history_kind_t service_kind = DDS_HISTORY_KEEP_LAST;
  std::int32_t ignored = 0;
  dds_qget_durability_service(qos, &cleanup, &service_kind, &q.durability_service_depth, &ignored, &ignored, &ignored);
  dds_qget_history(qos, &q.history, &q.depth);
  dds_qget_liveliness(qos, &q.liveliness, &q.lease_ns);
  dds_qget_deadline(qos, &q.deadline_ns);
  dds_qget_resource_limits(qos, &q.max_samples, &q.max_instances, &q.max_samples_per_instance);
  return q;
}

std::string contract_table() {
  std::string t =
      "| topic | type | key | cadence | reliability | durability | history | liveliness | deadline | resource limits |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const TopicInfo& topic : all_topics()) {
    const EndpointQos w = endpoint_qos(topic.profile, Endpoint::writer), r = endpoint_qos(topic.profile, Endpoint::reader);
    t += fmt::format("| `{}` | `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n", topic.name, topic.type_name, keys_of(*topic.descriptor),
                     topic.cadence == Cadence::every_tick ? "every tick" : "sporadic", both(reliability_of(w), reliability_of(r)),
                     both(durability_of(w), durability_of(r)), both(history_of(w), history_of(r)), both(liveliness_of(w), liveliness_of(r)),
                     both(seconds(w.deadline_ns), seconds(r.deadline_ns)), both(limits_of(w), limits_of(r)));
  }
  return t;
}

}  // namespace tecs::dds
