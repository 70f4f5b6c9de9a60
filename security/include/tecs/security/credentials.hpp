#pragma once
// A node's DDS Security credentials from a keystore (keystore_layout.hpp), checked before the
// node joins the domain, so that what Cyclone would refuse with a bare "not allowed by
// security" is an error naming the node and the file: a missing or unreadable file, a
// certificate that is expired or not yet valid or signed by another CA, a key that is not the
// certificate's, a governance or permissions document not signed by the permissions CA, or
// permissions that hold no valid grant for the node's certificate.

#include <filesystem>
#include <string>
#include <vector>

#include "tecs/dds/participant_security.hpp"

namespace tecs::security {

//! The files of `node` in the keystore at dir, as absolute paths, once every check above has
//! passed; else throws SecurityError naming the node, the file and what is wrong.
dds::ParticipantSecurity node_credentials(const std::filesystem::path& dir, const std::string& node);

//! The names of the nodes the keystore holds (its nodes/ folders), sorted.
std::vector<std::string> keystore_nodes(const std::filesystem::path& dir);

//! Throws SecurityError unless name is a node name a keystore can hold: 1-64 of a-z, 0-9, '-', '_'.
void check_node_name(const std::string& name);

}  // namespace tecs::security
