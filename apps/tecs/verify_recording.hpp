#pragma once
// What `tecs verify` takes from a recording, decoded by the schemas it stores: the scenario
// (recorded tecs/Scenario, or --scenario), every tick's sensor frame and guidance, and the
// commands of one controller (by source name), each with whether it was held.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "recording_decoders.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"

namespace tecs::apps {

//! A recording that cannot be verified (exit status 2).
class UnusableRecording : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordedCommand {
  core::ActuatorCommand command;
  bool held = false;  //!< the node sent its last command again: its law did not run on this tick
};

struct RecordedRun {
  core::Scenario scenario;
  std::map<std::int64_t, core::SensorFrame> frames;
  std::map<std::int64_t, core::Guidance> guidance;
  std::map<std::int64_t, RecordedCommand> commands;  //!< of the source asked
  bool complete = true;                              //!< the file was closed (false: a recorder killed mid-run)
};

//! The recording's first tecs/Scenario sample, parsed; throws UnusableRecording when there is none.
core::Scenario recorded_scenario(recording::McapReader& reader, RecordingDecoders& decoders, const std::string& file);

//! Throws UnusableRecording naming the file, topic, tick and field of what does not fit.
RecordedRun read_recorded_run(const std::string& file, const std::string& scenario_path, const std::string& source);

}  // namespace tecs::apps
