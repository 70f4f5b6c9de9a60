// `tecs config --host ADDRESS|INTERFACE --peers ADDRESS...`: the Cyclone DDS configuration of one
// host of a lab (docs/dds.md, Network), for every node on that host (--dds-config FILE).
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "tecs/dds/network_config.hpp"
#include "tecs/exec/log.hpp"

namespace tecs::apps {

namespace {

struct ConfigOptions {
  std::string host;
  std::vector<std::string> peers;
  std::string out;  // empty: stdout
};

int run_config(const ConfigOptions& o) {
  const std::string xml = dds::host_config_xml(dds::HostNetwork{o.host, o.peers});
  if (o.out.empty()) {
    std::cout << xml;
    return 0;
  }
  std::ofstream file(o.out);
  file << xml;
  if (!file) throw std::runtime_error("cannot write " + o.out);
  exec::log::info("wrote {}: interface {}, peers {}", o.out, o.host, o.peers.size());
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
  cmd->add_option("--host", opt->host, "This host's interface: its address (192.168.10.2) or its name (eth1)")->required();
  cmd->add_option("--peers", opt->peers, "Every host's address, this one's too")->required();
  cmd->add_option("--out", opt->out, "Write it here (default: stdout)");
  return [opt] { return run_config(*opt); };
}

}  // namespace tecs::apps
