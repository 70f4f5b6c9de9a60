#include "tecs/dds/network_config.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace tecs::dds {

namespace {

// An address or host name, and nothing that could break out of an XML attribute.
bool plain_name(const std::string& s) {
  return !s.empty() && s.size() <= 253 && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == ':' || c == '_';
  });
}

}  // namespace

std::string host_config_xml(const HostNetwork& n) {
  if (!plain_name(n.interface))
    throw std::invalid_argument("the host's interface '" + n.interface + "' is not an interface name or address");
  if (n.peers.empty()) throw std::invalid_argument("no peers: name every host's address (this one's too)");
  for (const auto& p : n.peers) {
    if (!plain_name(p)) throw std::invalid_argument("peer '" + p + "' is not an address or host name");
  }
  const bool address =
      std::all_of(n.interface.begin(), n.interface.end(), [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == ':'; });
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
       "<!-- TECS Cyclone DDS configuration for one host of a multi-host run (tecs config, tecs launch --hosts;\n"
       "     docs/dds.md, Network): this interface only, multicast off, unicast discovery to the peers, a 5 s\n"
       "     participant lease (a link cut for less keeps every peer and what it has not yet acknowledged). -->\n"
       "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
       "  <Domain Id=\"any\">\n"
       "    <General>\n"
       "      <Interfaces>\n"
       "        <NetworkInterface "
    << (address ? "address" : "name") << "=\"" << n.interface
    << "\" />\n"
       "      </Interfaces>\n"
       "      <AllowMulticast>false</AllowMulticast>\n"
       "    </General>\n"
       "    <Discovery>\n"
       "      <ParticipantIndex>auto</ParticipantIndex>\n"
       "      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>\n"
       "      <Peers>\n";
  for (const auto& p : n.peers) x << "        <Peer address=\"" << p << "\" />\n";
  x << "      </Peers>\n"
       "      <LeaseDuration>5s</LeaseDuration>\n"
       "    </Discovery>\n"
       "    <Internal>\n"
       "      <!-- Fast recovery of a lost datagram (a lab's link loses some): heartbeats every 1 ms while\n"
       "           data is unacknowledged, NACKs and ACKs at once. Cyclone's defaults (100 ms heartbeat, 100 ms\n"
       "           NACK delay) stalled a lockstep loop about 90 ms per lost datagram; this costs about 5 us a\n"
       "           tick when nothing is lost (docs/dds.md, Network). -->\n"
       "      <HeartbeatInterval min=\"1ms\" minsched=\"1ms\" max=\"10ms\">1ms</HeartbeatInterval>\n"
       "      <NackDelay>0ms</NackDelay>\n"
       "      <AutoReschedNackDelay>20ms</AutoReschedNackDelay>\n"
       "      <PreEmptiveAckDelay>1ms</PreEmptiveAckDelay>\n"
       "      <AckDelay>1ms</AckDelay>\n"
       "      <Watermarks>\n"
       "        <WhcHigh>8MB</WhcHigh>\n"
       "        <WhcHighInit>8MB</WhcHighInit>\n"
       "        <WhcAdaptive>false</WhcAdaptive>\n"
       "      </Watermarks>\n"
       "    </Internal>\n"
       "  </Domain>\n"
       "</CycloneDDS>\n";
  return x.str();
}

}  // namespace tecs::dds
