#pragma once
// launch.json, the record of a launch: domain, partition, mode, every node's pid, command line
// and exit, restarts, the nodes left out and how to start them, hosts, handovers. Written whole
// and atomically (a new file renamed over the old) at every change.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "tecs/launch/launch_plan.hpp"

namespace tecs::launch {

class LaunchRecord {
 public:
  //! The record's start: scenario, domain, partition, mode, CPUs, priority, security.
  LaunchRecord(const LaunchPlan& plan, const LaunchOptions& options);
  nlohmann::json& json() { return json_; }
  //! Writes OUT/launch.json now, whole or not at all; a failure (a full disk) is logged once
  //! and kept (failure()), never thrown: the launcher goes on supervising its nodes.
  void save();
  //! The last save that failed, if one did.
  const std::optional<std::string>& failure() const { return failure_; }

 private:
  std::filesystem::path file_;
  nlohmann::json json_;
  std::optional<std::string> failure_;
};

}  // namespace tecs::launch
