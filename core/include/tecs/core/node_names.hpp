#pragma once
// The names of the stack's nodes and command sources, written once: a node's name on
// tecs/NodeStatus and tecs/RateGroupHealth, its log's name, its binary (tecs-NAME), its
// keystore identity, and (for reel controllers) its source on tecs/ActuatorCommand.

#include <string>
#include <string_view>

namespace tecs::core::names {

inline constexpr std::string_view kPlant = "plant";
inline constexpr std::string_view kReelController = "reel-controller";  //!< also the source applied from tick 0
inline constexpr std::string_view kStandbyController = "reel-controller-standby";
inline constexpr std::string_view kCrawler = "crawler";
inline constexpr std::string_view kRecorder = "recorder";
inline constexpr std::string_view kBridge = "bridge";

//! The source of a reel controller of implementation `implementation` swapped in at a tick.
inline std::string swapped_in_source(std::string_view implementation) {
  return std::string(kReelController) + "-" + std::string(implementation);
}
//! Whether a node (or source) name is a reel controller's: the first, its standby, one swapped in.
inline bool is_reel_controller(std::string_view name) { return name.substr(0, kReelController.size()) == kReelController; }

}  // namespace tecs::core::names
