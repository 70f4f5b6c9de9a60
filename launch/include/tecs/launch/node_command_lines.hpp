#pragma once
// The command line of each kind of node a launch starts, one function per kind: what a user
// types to start that node by hand in the run's place (`tecs launch --without NODE` prints it).

#include <filesystem>
#include <string>
#include <vector>

#include "tecs/launch/launch_options.hpp"
#include "tecs/launch/launch_plan.hpp"

namespace tecs::launch {

//! What every command line is made from: the options, the plan so far (domain, partition,
//! placement, swaps, who records), the binaries' folder and the topics recorded.
struct CommandLineInputs {
  const LaunchOptions& options;
  const LaunchPlan& plan;
  std::filesystem::path bin;
  std::vector<std::string> recorded_topics;
};

std::vector<std::string> plant_command_line(const CommandLineInputs& in);
//! node: reel-controller, reel-controller-standby, or a swapped-in reel-controller-X.
std::vector<std::string> reel_controller_command_line(const CommandLineInputs& in, const std::string& node);
std::vector<std::string> crawler_command_line(const CommandLineInputs& in);
std::vector<std::string> recorder_command_line(const CommandLineInputs& in);
std::vector<std::string> bridge_command_line(const CommandLineInputs& in);

//! The topics a launch records: --record-topics, or every one but the per-instance telemetry
//! (unless --record-instances).
std::vector<std::string> recorded_topics(const LaunchOptions& options);

}  // namespace tecs::launch
