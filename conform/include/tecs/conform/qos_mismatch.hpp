#pragma once
// An endpoint of the node that DDS found incompatible with ours: which topic, which policy
// (DDS's last incompatible policy), and how many such endpoints.

#include <cstdint>
#include <string>
#include <vector>

#include <dds/dds.h>

namespace tecs::conform {

struct QosMismatch {
  std::string topic;
  std::string policy;   //!< "DURABILITY", "RELIABILITY", ...
  bool offered = true;  //!< our writer offered less than a reader of the node requested (else: a writer of the node offered less)
  std::uint32_t count = 0;
};

//! Readers of the node that requested more than our writer offers.
std::vector<QosMismatch> offered_mismatches(dds_entity_t our_writer, const std::string& topic);
//! Writers of the node that offer less than our reader requests.
std::vector<QosMismatch> requested_mismatches(dds_entity_t our_reader, const std::string& topic);
//! "tecs/SensorFrame: a reader of the node requests an incompatible DURABILITY (the contract: tecs contract)".
std::string describe(const QosMismatch& m);
//! DDS's name of a QoS policy id.
std::string policy_name(dds_qos_policy_id_t id);

}  // namespace tecs::conform
