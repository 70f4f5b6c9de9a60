#include "tecs/conform/qos_mismatch.hpp"

namespace tecs::conform {

std::string policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "PRESENTATION";
    case DDS_PARTITION_QOS_POLICY_ID:
      return "PARTITION";
    default:
      return "policy " + std::to_string(static_cast<int>(id));
  }
}

std::vector<QosMismatch> offered_mismatches(dds_entity_t our_writer, const std::string& topic) {
  dds_offered_incompatible_qos_status_t s{};
  if (dds_get_offered_incompatible_qos_status(our_writer, &s) != DDS_RETCODE_OK || s.total_count == 0) return {};
  return {{topic, policy_name(static_cast<dds_qos_policy_id_t>(s.last_policy_id)), true, s.total_count}};
}

std::vector<QosMismatch> requested_mismatches(dds_entity_t our_reader, const std::string& topic) {
  dds_requested_incompatible_qos_status_t s{};
  if (dds_get_requested_incompatible_qos_status(our_reader, &s) != DDS_RETCODE_OK || s.total_count == 0) return {};
  return {{topic, policy_name(static_cast<dds_qos_policy_id_t>(s.last_policy_id)), false, s.total_count}};
}

std::string describe(const QosMismatch& m) {
  return m.topic + ": " + (m.offered ? "a reader of the node requests" : "a writer of the node offers") + " an incompatible " + m.policy +
         " (" + std::to_string(m.count) + " endpoint" + (m.count == 1 ? "" : "s") + "; the contract: tecs contract)";
}

}  // namespace tecs::conform
