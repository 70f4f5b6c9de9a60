#pragma once
// Where a TECS keystore keeps its files (tecs security init DIR):
//   DIR/identity_ca.pem, identity_ca.key.pem        the CA that signs every node's identity
//   DIR/permissions_ca.pem, permissions_ca.key.pem  the CA that signs governance and permissions
//   DIR/governance.xml, governance.p7s              the domain's rules, and their signed form
//   DIR/nodes/NAME/identity.pem, identity.key.pem   a node's certificate and private key
//   DIR/nodes/NAME/permissions.xml, permissions.p7s what the node may publish and read, signed
// Keys are written with mode 0600. The two CA keys are needed only to add nodes: a bench keeps
// them off the machines that run nodes.

#include <filesystem>
#include <string>

namespace tecs::security {

struct KeystoreLayout {
  std::filesystem::path dir;

  std::filesystem::path identity_ca() const { return dir / "identity_ca.pem"; }
  std::filesystem::path identity_ca_key() const { return dir / "identity_ca.key.pem"; }
  std::filesystem::path permissions_ca() const { return dir / "permissions_ca.pem"; }
  std::filesystem::path permissions_ca_key() const { return dir / "permissions_ca.key.pem"; }
  std::filesystem::path governance_xml() const { return dir / "governance.xml"; }
  std::filesystem::path governance() const { return dir / "governance.p7s"; }
  std::filesystem::path node_dir(const std::string& node) const { return dir / "nodes" / node; }
  std::filesystem::path certificate(const std::string& node) const { return node_dir(node) / "identity.pem"; }
  std::filesystem::path private_key(const std::string& node) const { return node_dir(node) / "identity.key.pem"; }
  std::filesystem::path permissions_xml(const std::string& node) const { return node_dir(node) / "permissions.xml"; }
  std::filesystem::path permissions(const std::string& node) const { return node_dir(node) / "permissions.p7s"; }
};

}  // namespace tecs::security
