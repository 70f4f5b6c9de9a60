// tecs-recorder: records every TECS topic of a run into one MCAP file (recorder.hpp). Started
// by `tecs launch` when the plant is not its own (--without plant; ours records itself) with the
// run's domain and partition; `tecs record` does the same from the command-line tool.

#include <CLI/CLI.hpp>

#include "tecs/core/node_names.hpp"

#include "tecs/exec/log.hpp"
#include "tecs/nodes/guarded_main.hpp"
#include "tecs/nodes/node_options.hpp"
#include "tecs/nodes/recorder.hpp"

namespace {
int run_main(int argc, char** argv) {
  tecs::nodes::RecorderOptions opt;
  CLI::App app{
      "TECS recorder node: writes every TECS topic of a run to one MCAP file (CDR as DDS carried it,\n"
      "the IDL as schema, logged at sim time). Stops after the final tick, on SIGINT/SIGTERM or --duration.\n"
      "Exit status: 0 recorded, no loss; 1 error; 2 stopped by a signal; 3 samples lost.\n"
      "Example: tecs-recorder --domain 7 --partition tecs-1 --out out/crawl/recording.mcap"};
  tecs::nodes::add_recorder_options(app, opt);
  tecs::exec::log::Options log;
  tecs::nodes::add_log_options(app, log);
  CLI11_PARSE(app, argc, argv);
  try {
    const tecs::exec::log::Session session(std::string(tecs::core::names::kRecorder), log);
    return tecs::nodes::run_recorder(opt);
  } catch (const std::exception& e) {
    tecs::exec::log::error("{}", e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  return tecs::nodes::guarded_main("tecs-recorder", [&] { return run_main(argc, argv); });
}
