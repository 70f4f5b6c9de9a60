#pragma once
// The DDS Security files one participant runs with (OMG DDS Security 1.1, Cyclone's built-in
// plugins: X.509 authentication, signed governance and permissions, AES-GCM cryptography).
// tecs::security finds and checks them in a keystore (security/); here they only become the
// participant's QoS properties, and name the node and its permissions when DDS Security
// refuses an endpoint.

#include <string>

namespace tecs::dds {

struct ParticipantSecurity {
  std::string node;                  //!< the identity's name in the keystore ("plant", "reel-controller", ...)
  std::string identity_ca;           //!< PEM file: the CA that signed every identity
  std::string identity_certificate;  //!< PEM file: this node's certificate
  std::string private_key;           //!< PEM file: this node's private key
  std::string permissions_ca;        //!< PEM file: the CA that signed governance and permissions
  std::string governance;            //!< S/MIME file: the domain's governance document
  std::string permissions;           //!< S/MIME file: what this node may publish and subscribe to
};

}  // namespace tecs::dds
