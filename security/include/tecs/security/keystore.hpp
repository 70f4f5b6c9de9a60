#pragma once
// Making a TECS keystore (keystore_layout.hpp) with OpenSSL: two CAs (identities, and
// permissions), the domain's governance, and one identity and signed permissions per node.
// `tecs security init DIR` makes the CAs, the governance and every node TECS ships
// (tecs_node_grants); `tecs security add-node` a node someone brings.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tecs/security/permission_grants.hpp"

namespace tecs::security {

//! When certificates and permissions are valid: from `not_before` (seconds since the epoch) for
//! `days`.
struct Validity {
  std::int64_t not_before_s = 0;  //!< 0: an hour before now (clocks of a bench differ a little)
  int days = 3650;
};

//! Every topic name TECS has, in the order tools list them.
const std::vector<std::string>& tecs_topics();

//! The grant of each node TECS ships: the plant, reel-controller and crawler nodes; the
//! recorder and the live view's bridge (read everything, publish nothing); replay (publishes
//! what a plant publishes, and the planner's guidance, and reads the nodes' answers, as tecs
//! replay and tecs verify do); and
//! operator (tecs swap's handover and maneuver requests). docs/dds.md, Security.
const std::vector<NodeGrant>& tecs_node_grants();

//! Makes the keystore at dir (created if missing; refused if it already holds one).
void init_keystore(const std::filesystem::path& dir, const Validity& validity);

//! Adds (or replaces) a node: a key, a certificate signed by the identity CA, and permissions
//! signed by the permissions CA. Refuses a topic TECS does not have.
void add_node(const std::filesystem::path& dir, const NodeGrant& grant, const Validity& validity);

}  // namespace tecs::security
