// `tecs record`: records every TECS topic of a running system (a launch, a hardware bench) to
// one MCAP file, as the tecs-recorder node does for `tecs launch` (apps/nodes/recorder.hpp).
#include <memory>

#include "commands.hpp"
#include "tecs/nodes/recorder.hpp"

namespace tecs::apps {

CommandRunner add_record_command(CLI::App& app) {
  auto opt = std::make_shared<nodes::RecorderOptions>();
  auto* cmd = app.add_subcommand(
      "record",
      "Record every TECS topic on a DDS domain and partition to one MCAP file (CDR as DDS carried it,\n"
      "tecs.idl as the schema, logged at sim time), until the final tick, Ctrl-C or --duration.\n"
      "Exit status: 0 recorded, no loss; 1 error; 2 stopped by a signal (file complete) or no run within --idle-timeout;\n"
      "3 samples lost.\n"
      "Example: tecs record --domain 7 --partition tecs-1 --out out/bench/recording.mcap");
  nodes::add_recorder_options(*cmd, *opt);
  return [opt] {
    opt->announce = true;
    return nodes::run_recorder(*opt);
  };
}

}  // namespace tecs::apps
