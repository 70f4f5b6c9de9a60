#pragma once
// A Cyclone DDS configuration for one host of a run spread over several (docs/dds.md, Network):
// the host's own interface only, multicast off, unicast discovery to every peer host's address,
// and otherwise the built-in configuration's settings (participant indices, the 2 s lease, the
// writers' watermark). `tecs config` writes one for a real lab; `tecs launch --hosts` one per
// node on the hosts it makes.

#include <string>
#include <vector>

namespace tecs::dds {

struct HostNetwork {
  std::string interface;           //!< the host's interface name ("eth1") or its address ("10.77.0.2")
  std::vector<std::string> peers;  //!< every host's address (this one's too: its other processes)
};

//! The configuration's XML text; throws std::invalid_argument naming what is missing or unsafe
//! (no interface, no peer, a peer that is not a plain address or host name).
std::string host_config_xml(const HostNetwork& network);

}  // namespace tecs::dds
