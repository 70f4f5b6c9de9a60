#pragma once
// The two XML documents of DDS Security access control (OMG DDS Security 1.1, 9.4.1.2
// governance, 9.4.1.3 permissions), as TECS writes them, and the little of a permissions
// document a node checks before it joins (whose grant, valid when).
//
// Governance (one per domain, every node the same): unauthenticated participants are not
// admitted, joining is access-controlled, discovery and liveliness are encrypted, and every
// topic's data is encrypted and authenticated (AES-GCM, data_protection_kind ENCRYPT), its
// submessages signed (metadata_protection_kind SIGN: a forged heartbeat or acknowledgement is
// dropped), with read and write access control on.
// Permissions (one per node): one grant for the node's certificate subject, allowing exactly
// the listed topics to be published and subscribed to, in the domains DDS Security allows (0-230) and any
// partition (each run makes its own), and denying everything else.

#include <cstdint>
#include <string>
#include <vector>

namespace tecs::security {

struct NodeGrant {
  std::string node;                    //!< the keystore's name for it
  std::vector<std::string> publish;    //!< topic names it may write
  std::vector<std::string> subscribe;  //!< topic names it may read
};

//! Validity of a grant, as the document states it ("2026-12-21T14:30:00", UTC).
struct GrantValidity {
  std::string subject_name;
  std::string not_before;
  std::string not_after;
};

//! A time as a permissions document's validity states it: "2026-12-21T14:30:00" (UTC), from
//! seconds since the epoch.
std::string grant_time(std::int64_t seconds);

//! The subject every TECS certificate has for a node: "CN=NAME,O=TECS" (RFC 2253).
std::string node_subject(const std::string& node);

std::string governance_xml();
std::string permissions_xml(const NodeGrant& grant, const std::string& not_before, const std::string& not_after);
//! Every grant's subject and validity in a permissions document's text (the signed content).
std::vector<GrantValidity> grant_validities(const std::string& permissions_text);

}  // namespace tecs::security
