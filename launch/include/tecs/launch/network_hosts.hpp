#pragma once
// Hosts for a run spread over several (`tecs launch --hosts FILE`, docs/dds.md Network): the
// hosts file, which node runs on which host, and the hosts themselves as network namespaces
// this machine makes for the run: one per host, each with one interface (tecs0) and its own
// address in a private subnet, joined by veth pairs on a bridge that lives in a namespace of its
// own. Nothing is added to the machine's own namespace; everything is deleted with the run.

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tecs::launch {

struct Host {
  std::string name;                //!< also the namespace's suffix
  std::string address;             //!< IPv4, in the run's private subnet
  std::vector<std::string> nodes;  //!< plant, reel-controller, crawler (the others follow: host_of)
  double drop_percent = 0.0;       //!< a lossy link: this share of the datagrams coming in is dropped at random [%]
  double cut_after_s = -1.0;       //!< a cut link: from this long after the run's first tick [s] (< 0: none)
  double cut_for_s = 0.0;          //!< for this long [s], every datagram in and out dropped
};

struct HostsFile {
  std::filesystem::path file;
  int prefix_length = 24;  //!< the subnet's, on every host's interface
  std::vector<Host> hosts;
};

//! Reads a hosts file; a bad one is refused naming file:line:column and the key.
HostsFile load_hosts(const std::filesystem::path& file);

//! The host a node of the run runs on: as the file says; a standby or swapped-in reel controller
//! where the reel controller is; the recorder and the live bridge with the plant.
const Host& host_of(const HostsFile& hosts, const std::string& node);

//! The interface every host has.
inline constexpr const char* kHostInterface = "tecs0";

//! `ip`, from PATH or /usr/sbin, /sbin (a root's tool); throws when there is none.
std::string ip_tool();
std::string find_ip_tool();  //!< the search itself (ip_tool keeps its answer)

//! The namespaces of one run, made in the constructor (needs CAP_NET_ADMIN: root) and deleted
//! in the destructor. tag names them: tecs-TAG-HOST, and tecs-TAG-switch for the bridge. A
//! host's lossy link and cut are iptables rules in its namespace (the `statistic` match; netem
//! is not available here); the cuts run on a thread of their own from construction.
class NetworkHosts {
 public:
  //! `run_started` says when the run's first tick has been taken (polled every 10 ms by the cuts'
  //! thread; the cuts' times count from then); none: from construction.
  NetworkHosts(const HostsFile& hosts, const std::string& tag, std::function<bool()> run_started = {});
  ~NetworkHosts();
  //! Datagrams dropped so far on the host's link (its lossy link's and its cut's rules).
  std::uint64_t dropped(const std::string& host) const;
  NetworkHosts(const NetworkHosts&) = delete;
  NetworkHosts& operator=(const NetworkHosts&) = delete;
  static std::string netns(const std::string& tag, const std::string& host) { return "tecs-" + tag + "-" + host; }

 private:
  void cut_links();
  std::function<bool()> run_started_;
  std::uint64_t rule_drops(const std::string& host) const;  // the DROP rules' counters now
  HostsFile hosts_;
  std::string tag_;
  std::vector<std::string> made_;  // namespaces, in the order made
  mutable std::mutex lock_;
  std::map<std::string, std::uint64_t> cut_dropped_;  // by a cut's rules, counted before they went
  std::condition_variable stop_changed_;
  bool stopping_ = false;
  std::thread cuts_;
};

}  // namespace tecs::launch
