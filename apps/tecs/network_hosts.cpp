#include "network_hosts.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "tecs/exec/log.hpp"

extern char** environ;

namespace tecs::apps {

namespace fs = std::filesystem;

namespace {

std::string where(const fs::path& file, const YAML::Node& n, const std::string& key) {
  const YAML::Mark m = n.Mark();
  return file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": " + key;
}

bool ipv4(const std::string& s) {
  int parts = 0;
  std::size_t from = 0;
  while (from <= s.size()) {
    const std::size_t dot = std::min(s.find('.', from), s.size());
    const std::string p = s.substr(from, dot - from);
    if (p.empty() || p.size() > 3 || !std::all_of(p.begin(), p.end(), ::isdigit) || std::stoi(p) > 255) return false;
    ++parts;
    from = dot + 1;
  }
  return parts == 4;
}

bool host_name(const std::string& s) {
  return !s.empty() && s.size() <= 20 &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

// Runs `ip ARGS...`; throws with its command line when it fails.
void ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {ip_tool()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> a;
  for (auto& s : argv) a.push_back(s.data());
  a.push_back(nullptr);
  pid_t pid = 0;
  std::string line;
  for (const auto& s : argv) line += (line.empty() ? "" : " ") + s;
  if (posix_spawn(&pid, a[0], nullptr, nullptr, a.data(), environ) != 0) throw std::runtime_error("cannot run " + line);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("'" + line + "' failed" + (geteuid() != 0 ? " (network namespaces need root)" : ""));
  }
}

}  // namespace

std::string ip_tool() {
  std::vector<std::string> dirs;
  if (const char* path = std::getenv("PATH")) {
    std::string p = path;
    for (std::size_t from = 0; from <= p.size();) {
      const std::size_t colon = std::min(p.find(':', from), p.size());
      dirs.push_back(p.substr(from, colon - from));
      from = colon + 1;
    }
  }
  dirs.insert(dirs.end(), {"/usr/sbin", "/sbin", "/usr/bin", "/bin"});
  for (const auto& d : dirs) {
    if (!d.empty() && ::access((fs::path(d) / "ip").c_str(), X_OK) == 0) return (fs::path(d) / "ip").string();
  }
  throw std::runtime_error("no 'ip' (Debian's iproute2) to make the hosts' network namespaces");
}

HostsFile load_hosts(const fs::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  HostsFile h;
  h.file = file;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "hosts" && key != "prefix_length") throw std::runtime_error(where(file, kv.first, key) + ": unknown key (hosts, prefix_length)");
  }
  if (root["prefix_length"]) {
    h.prefix_length = root["prefix_length"].as<int>();
    if (h.prefix_length < 8 || h.prefix_length > 30) throw std::runtime_error(where(file, root["prefix_length"], "prefix_length") + ": 8-30");
  }
  const YAML::Node list = root["hosts"];
  if (!list || !list.IsSequence() || list.size() == 0) throw std::runtime_error(file.string() + ": hosts: a list of hosts is needed");
  std::set<std::string> names, addresses, nodes;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string at = "hosts[" + std::to_string(i) + "]";
    Host host;
    if (!n["name"] || !host_name(host.name = n["name"].as<std::string>())) {
      throw std::runtime_error(where(file, n, at + ".name") + ": 1-20 of a-z, 0-9 and '-'");
    }
    if (!n["address"] || !ipv4(host.address = n["address"].as<std::string>())) {
      throw std::runtime_error(where(file, n, at + ".address") + ": an IPv4 address, e.g. 10.77.0.1");
    }
    if (n["nodes"]) host.nodes = n["nodes"].as<std::vector<std::string>>();
    for (const auto& node : host.nodes) {
      if (node != "plant" && node != "reel-controller" && node != "crawler") {
        throw std::runtime_error(where(file, n["nodes"], at + ".nodes") + ": no node " + node + " (plant, reel-controller, crawler)");
      }
      if (!nodes.insert(node).second) throw std::runtime_error(where(file, n["nodes"], at + ".nodes") + ": " + node + " is on two hosts");
    }
    if (!names.insert(host.name).second) throw std::runtime_error(where(file, n, at + ".name") + ": " + host.name + " twice");
    if (!addresses.insert(host.address).second) throw std::runtime_error(where(file, n, at + ".address") + ": " + host.address + " twice");
    h.hosts.push_back(host);
  }
  return h;
}

const Host& host_of(const HostsFile& hosts, const std::string& node) {
  const std::string placed = node.rfind("reel-controller", 0) == 0 ? "reel-controller" : (node == "crawler" ? "crawler" : "plant");
  for (const auto& h : hosts.hosts) {
    if (std::find(h.nodes.begin(), h.nodes.end(), placed) != h.nodes.end()) return h;
  }
  throw std::runtime_error(hosts.file.string() + ": no host runs " + placed + " (each host's nodes: plant, reel-controller, crawler)");
}

NetworkHosts::NetworkHosts(const HostsFile& hosts, const std::string& tag) {
  try {
    const std::string sw = netns(tag, "switch");
    ip({"netns", "add", sw});
    made_.push_back(sw);
    ip({"-n", sw, "link", "add", "br0", "type", "bridge"});
    ip({"-n", sw, "link", "set", "br0", "up"});
    for (std::size_t i = 0; i < hosts.hosts.size(); ++i) {
      const Host& h = hosts.hosts[i];
      const std::string ns = netns(tag, h.name);
      ip({"netns", "add", ns});
      made_.push_back(ns);
      const std::string port = std::string("p").append(std::to_string(i));  // (not "p" + ...: a GCC 12 -Wrestrict false alarm)
      ip({"-n", sw, "link", "add", port, "type", "veth", "peer", "name", kHostInterface, "netns", ns});
      ip({"-n", sw, "link", "set", port, "master", "br0", "up"});
      ip({"-n", ns, "addr", "add", h.address + "/" + std::to_string(hosts.prefix_length), "dev", kHostInterface});
      ip({"-n", ns, "link", "set", kHostInterface, "up"});
      ip({"-n", ns, "link", "set", "lo", "up"});
    }
  } catch (...) {
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
      try {
        ip({"netns", "del", *it});
      } catch (const std::exception&) {
      }
    }
    throw;
  }
}

NetworkHosts::~NetworkHosts() {
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
    try {
      ip({"netns", "del", *it});
    } catch (const std::exception& e) {
      exec::log::warn("{}", e.what());
    }
  }
}

}  // namespace tecs::apps
