#pragma once
// launch.json, the record of a launch: domain, partition, mode, every node's pid, command line
// and exit, restarts, the nodes left out and how to start them, hosts, handovers. Written whole
// and atomically (a new file renamed over the old) at every change.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tecs/launch/launch_plan.hpp"

namespace tecs::launch {

class LaunchRecord {
 public:
  //! The record's start: scenario, domain, partition, mode, CPUs, priority, security.
  LaunchRecord(const LaunchPlan& plan, const LaunchOptions& options);
  nlohmann::json& json() { return json_; }
  //! Writes OUT/launch.json now.
  void save() const;

 private:
  std::filesystem::path file_;
  nlohmann::json json_;
};

}  // namespace tecs::launch
