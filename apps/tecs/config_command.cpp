// `tecs config --host ADDRESS|INTERFACE --peers ADDRESS...`: the Cyclone DDS configuration of one
// host of a lab (docs/dds.md, Network), for every node on that host (--dds-config FILE).
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <arpa/inet.h>
#include <net/if.h>

#include "commands.hpp"
#include "tecs/dds/network_config.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"

namespace tecs::apps {

namespace {

struct ConfigOptions {
  std::string host;
  std::vector<std::string> peers;
  std::string out;  // empty: stdout
};

bool is_address(const std::string& s) {
  unsigned char buffer[sizeof(in6_addr)];
  return inet_pton(AF_INET, s.c_str(), buffer) == 1 || inet_pton(AF_INET6, s.c_str(), buffer) == 1;
}

// --peers are addresses; --host is one of them, or the name of an interface of this machine.
void check_network(const ConfigOptions& o) {
  for (const auto& p : o.peers) {
    if (!is_address(p)) throw std::invalid_argument("--peers " + p + ": not an IPv4 or IPv6 address");
  }
  if (is_address(o.host)) {
    if (std::find(o.peers.begin(), o.peers.end(), o.host) == o.peers.end()) {
      throw std::invalid_argument("--host " + o.host + " is not among --peers: list every host's address, this one's too");
    }
    return;
  }
  if (if_nametoindex(o.host.c_str()) == 0) {
    throw std::invalid_argument("--host " + o.host + ": neither an address nor an interface of this machine (give the host's address)");
  }
}

int run_config(const ConfigOptions& o) {
  check_network(o);
  const std::string xml = dds::host_config_xml(dds::HostNetwork{o.host, o.peers});
  if (o.out.empty()) {
    std::cout << xml;
    return 0;
  }
  std::ofstream file(o.out);
  file << xml;
  if (!file) throw std::runtime_error("cannot write " + o.out);
  exec::say("tecs config: wrote {}: interface {}, {} peers", o.out, o.host, o.peers.size());
  return 0;
}

}  // namespace

CommandRunner add_config_command(CLI::App& app) {
  auto opt = std::make_shared<ConfigOptions>();
  auto* cmd = app.add_subcommand("config",
                                 "Write the Cyclone DDS configuration of one host of a lab: this host's interface only,\n"
                                 "multicast off, unicast discovery to every host (docs/dds.md, Network).\n"
                                 "Example: tecs config --host 192.168.10.2 --peers 192.168.10.1 192.168.10.2 192.168.10.3 --out bench.xml\n"
                                 "         tecs-reel-controller SCENARIO --domain 9 --partition hil --dds-config bench.xml");
  cmd->add_option(
         "--host", opt->host,
         "This host's interface: its address (192.168.10.2, one of --peers) or the name of one of this machine's interfaces (eth1)")
      ->required();
  cmd->add_option("--peers", opt->peers, "Every host's address, this one's too")->required();
  cmd->add_option("--out", opt->out, "Write it here (default: stdout)");
  return [opt] { return run_config(*opt); };
}

}  // namespace tecs::apps
