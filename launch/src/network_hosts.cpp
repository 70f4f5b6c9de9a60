#include "tecs/launch/network_hosts.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "tecs/core/node_names.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/core/yaml_precheck.hpp"
#include "tecs/core/yaml_reader.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/launch/spawn.hpp"

namespace tecs::launch {

namespace fs = std::filesystem;
namespace names = core::names;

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
  const int status = run_to_end(argv);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("'" + command_line(argv) + "' failed" + (geteuid() != 0 ? " (network namespaces need root)" : ""));
  }
}

// `ip netns exec NS iptables ARGS...`.
void iptables(const std::string& ns, const std::vector<std::string>& args) {
  std::vector<std::string> a = {"netns", "exec", ns, "iptables"};
  a.insert(a.end(), args.begin(), args.end());
  ip(a);
}

const std::vector<std::string> kCutIn = {"INPUT", "1", "-i", kHostInterface, "-j", "DROP", "-m", "comment", "--comment", "tecs-cut"};
const std::vector<std::string> kCutOut = {"OUTPUT", "1", "-o", kHostInterface, "-j", "DROP", "-m", "comment", "--comment", "tecs-cut"};

std::vector<std::string> with(const char* op, std::vector<std::string> rule) {
  if (std::string(op) == "-D") rule.erase(rule.begin() + 1);  // no position when deleting
  rule.insert(rule.begin(), op);
  return rule;
}

}  // namespace

std::string ip_tool() {
  static const std::string tool = find_ip_tool();  // looked for once: every host takes a dozen calls
  return tool;
}

std::string find_ip_tool() {
  std::vector<std::string> dirs;
  // getenv races only with setenv, which nothing in TECS calls.
  if (const char* path = std::getenv("PATH")) {  // NOLINT(concurrency-mt-unsafe)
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
  const std::string text = core::read_text_file(file);           // FileError names the path
  core::refuse_yaml_that_hangs_the_parser(text, file.string());  // as every YAML file of the project (yaml_precheck.hpp)
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
  HostsFile h;
  h.file = file;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "hosts" && key != "prefix_length")
      throw std::invalid_argument(where(file, kv.first, key) + ": unknown key (hosts, prefix_length)");
  }
  if (root["prefix_length"]) {
    h.prefix_length = root["prefix_length"].as<int>();
    if (h.prefix_length < 8 || h.prefix_length > 30)
      throw std::invalid_argument(where(file, root["prefix_length"], "prefix_length") + ": 8-30");
  }
  const YAML::Node list = root["hosts"];
  if (!list || !list.IsSequence() || list.size() == 0) throw std::invalid_argument(file.string() + ": hosts: a list of hosts is needed");
  std::set<std::string> names, addresses, nodes;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string at = "hosts[" + std::to_string(i) + "]";
    Host host;
    if (!n["name"] || !host_name(host.name = n["name"].as<std::string>())) {
      throw std::invalid_argument(where(file, n, at + ".name") + ": 1-20 of a-z, 0-9 and '-'");
    }
    if (!n["address"] || !ipv4(host.address = n["address"].as<std::string>())) {
      throw std::invalid_argument(where(file, n, at + ".address") + ": an IPv4 address, e.g. 10.77.0.1");
    }
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "address" && key != "nodes" && key != "drop_percent" && key != "cut") {
        throw std::invalid_argument(where(file, kv.first, at + "." + key) + ": unknown key (name, address, nodes, drop_percent, cut)");
      }
    }
    if (n["nodes"]) host.nodes = n["nodes"].as<std::vector<std::string>>();
    if (n["drop_percent"]) {
      host.drop_percent = n["drop_percent"].as<double>();
      if (!(host.drop_percent >= 0.0 && host.drop_percent < 100.0)) {
        throw std::invalid_argument(where(file, n["drop_percent"], at + ".drop_percent") + ": 0 to below 100 %");
      }
    }
    if (const YAML::Node cut = n["cut"]) {
      if (!cut["after_s"] || !cut["for_s"]) throw std::invalid_argument(where(file, cut, at + ".cut") + ": needs after_s and for_s");
      host.cut_after_s = cut["after_s"].as<double>();
      host.cut_for_s = cut["for_s"].as<double>();
      if (!(host.cut_after_s >= 0.0) || !(host.cut_for_s > 0.0))
        throw std::invalid_argument(where(file, cut, at + ".cut") + ": after_s >= 0, for_s > 0");
    }
    for (const auto& node : host.nodes) {
      if (node != names::kPlant && node != names::kReelController && node != names::kCrawler) {
        throw std::invalid_argument(where(file, n["nodes"], at + ".nodes") + ": no node " + node + " (plant, reel-controller, crawler)");
      }
      if (!nodes.insert(node).second)
        throw std::invalid_argument(where(file, n["nodes"], at + ".nodes") + ": " + node + " is on two hosts");
    }
    if (!names.insert(host.name).second) throw std::invalid_argument(where(file, n, at + ".name") + ": " + host.name + " twice");
    if (!addresses.insert(host.address).second)
      throw std::invalid_argument(where(file, n, at + ".address") + ": " + host.address + " twice");
    h.hosts.push_back(host);
  }
  return h;
}

const Host& host_of(const HostsFile& hosts, const std::string& node) {
  const std::string placed(names::is_reel_controller(node) ? names::kReelController
                                                           : (node == names::kCrawler ? names::kCrawler : names::kPlant));
  for (const auto& h : hosts.hosts) {
    if (std::find(h.nodes.begin(), h.nodes.end(), placed) != h.nodes.end()) return h;
  }
  throw std::invalid_argument(hosts.file.string() + ": no host runs " + placed + " (each host's nodes: plant, reel-controller, crawler)");
}

NetworkHosts::NetworkHosts(const HostsFile& hosts, const std::string& tag, std::function<bool()> run_started)
    : run_started_(std::move(run_started)), hosts_(hosts), tag_(tag) {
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
      if (h.drop_percent > 0.0) {
        iptables(ns, {"-A", "INPUT", "-i", kHostInterface, "-m", "statistic", "--mode", "random", "--probability",
                      std::to_string(h.drop_percent / 100.0), "-j", "DROP"});
      }
    }
    cuts_ = std::thread([this] { cut_links(); });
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

// Each host's cut, in time order: its link dropped in and out from after_s for for_s, counted
// from the run's first tick (a node's start-up, discovery included, takes its own time).
void NetworkHosts::cut_links() {
  if (run_started_) {
    std::unique_lock<std::mutex> held(lock_);
    while (!run_started_()) {
      if (stop_changed_.wait_for(held, std::chrono::milliseconds(10), [this] { return stopping_; })) return;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  auto at = [&](double s) {
    return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
  };
  std::vector<std::pair<double, std::pair<std::string, bool>>> events;  // time, host, cut (or mend)
  for (const auto& h : hosts_.hosts) {
    if (h.cut_after_s < 0) continue;
    events.push_back({h.cut_after_s, {h.name, true}});
    events.push_back({h.cut_after_s + h.cut_for_s, {h.name, false}});
  }
  std::sort(events.begin(), events.end());
  for (const auto& [t, what] : events) {
    std::unique_lock<std::mutex> held(lock_);
    if (stop_changed_.wait_until(held, at(t), [this] { return stopping_; })) return;
    const std::string ns = netns(tag_, what.first);
    try {
      held.unlock();
      const std::uint64_t before = what.second ? 0 : rule_drops(what.first);
      iptables(ns, with(what.second ? "-I" : "-D", kCutIn));
      iptables(ns, with(what.second ? "-I" : "-D", kCutOut));
      if (!what.second) {
        const std::uint64_t after = rule_drops(what.first);
        std::lock_guard<std::mutex> hold(lock_);
        cut_dropped_[what.first] += before - std::min(before, after);
      }
      exec::log::warn("host {}: link {} at {:.1f} s of the run", what.first, what.second ? "cut" : "back", t);
    } catch (const std::exception& e) {
      exec::log::error("host {}: {}", what.first, e.what());
    }
  }
}

std::uint64_t NetworkHosts::dropped(const std::string& host) const {
  std::uint64_t cut = 0;
  {
    std::lock_guard<std::mutex> hold(lock_);
    if (auto it = cut_dropped_.find(host); it != cut_dropped_.end()) cut = it->second;
  }
  return rule_drops(host) + cut;
}

std::uint64_t NetworkHosts::rule_drops(const std::string& host) const {
  const std::string command = ip_tool() + " netns exec " + netns(tag_, host) + " iptables -L -v -n -x 2>/dev/null";
  std::uint64_t total = 0;
  if (FILE* p = popen(command.c_str(), "r")) {
    char line[512];
    while (fgets(line, sizeof line, p)) {
      unsigned long long packets = 0;
      char target[32] = {0};
      if (std::sscanf(line, " %llu %*s %31s", &packets, target) == 2 && std::string(target) == "DROP") total += packets;
    }
    pclose(p);
  }
  return total;
}

NetworkHosts::~NetworkHosts() {
  {
    std::lock_guard<std::mutex> hold(lock_);
    stopping_ = true;
  }
  stop_changed_.notify_all();
  if (cuts_.joinable()) cuts_.join();
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
    try {
      ip({"netns", "del", *it});
    } catch (const std::exception& e) {
      exec::log::warn("{}", e.what());
    }
  }
}

}  // namespace tecs::launch
