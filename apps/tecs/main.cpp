// tecs — the one entry point of the Tether Elevator/Crawler System prototype.
#include <exception>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "error_status.hpp"
#include "tecs/exec/launcher_watch.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/nodes/guarded_main.hpp"
#include "tecs/nodes/node_options.hpp"

namespace {

// An argument that names no command is an error, also with --help after it (CLI11 would take
// it as a positional of the top level and show the main help with status 0).
std::string unknown_command(int argc, char** argv, const std::map<std::string, tecs::apps::CommandRunner>& runners) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--log-level" || a == "--log-file") {
      ++i;  // its value
      continue;
    }
    if (a.empty() || a[0] == '-') continue;
    return runners.count(a) ? std::string() : a;
  }
  return {};
}

}  // namespace

namespace {
int run_main(int argc, char** argv) {
  tecs::exec::stop_when_launcher_dies();  // tecs bridge, started by tecs launch --live
  CLI::App app{
      "TECS: simulate and control the Tether Elevator/Crawler System (Lorenzini et al.).\n"
      "Examples:\n  tecs sim scenarios/station_keeping.yaml --out out/station_keeping\n"
      "  tecs run scenarios/crawl_1km_to_5km.yaml --out out/crawl\n"
      "  tecs analyze out/crawl\n"
      "  tecs sweep scenarios/sweeps/mht_alpha_gamma.yaml --out out/sweep\n"
      "  tecs verify out/crawl/recording.mcap --controller paper"};
  app.name("tecs");  // the usage line says `tecs launch`, not the binary's path
  app.require_subcommand(1);
  app.fallthrough();  // --log-level and --log-file after the command name too
  tecs::exec::log::Options log;
  tecs::nodes::add_log_options(app, log);
  std::map<std::string, tecs::apps::CommandRunner> runners;
  runners["sim"] = tecs::apps::add_sim_command(app);
  runners["run"] = tecs::apps::add_run_command(app);
  runners["launch"] = tecs::apps::add_launch_command(app);
  runners["swap"] = tecs::apps::add_swap_command(app);
  runners["analyze"] = tecs::apps::add_analyze_command(app);
  runners["sweep"] = tecs::apps::add_sweep_command(app);
  runners["record"] = tecs::apps::add_record_command(app);
  runners["export"] = tecs::apps::add_export_command(app);
  runners["verify"] = tecs::apps::add_verify_command(app);
  runners["replay"] = tecs::apps::add_replay_command(app);
  runners["bridge"] = tecs::apps::add_bridge_command(app);
  runners["security"] = tecs::apps::add_security_command(app);
  runners["config"] = tecs::apps::add_config_command(app);
  runners["contract"] = tecs::apps::add_contract_command(app);
  runners["conform"] = tecs::apps::add_conform_command(app);
  for (auto* sub : app.get_subcommands({})) {
    sub->fallthrough();
    for (auto* nested : sub->get_subcommands({})) nested->fallthrough();  // tecs security init, add-node; tecs sweep report, collect
  }
  if (const std::string bad = unknown_command(argc, argv, runners); !bad.empty()) {
    const tecs::exec::log::Session session("tecs", {});
    std::string known;
    for (const auto& [name, run] : runners) known += (known.empty() ? "" : ", ") + name;
    tecs::exec::log::error("tecs: no command {} (commands: {}; tecs --help)", bad, known);
    return tecs::core::exit_code(tecs::core::ExitStatus::bad_input);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are CLI11's "successes"; every other parse error is bad input.
    const int code = app.exit(e);
    return code == 0 ? 0 : tecs::core::exit_code(tecs::core::ExitStatus::bad_input);
  }
  for (const auto& [name, run] : runners) {
    if (app.got_subcommand(name)) {
      try {
        const tecs::exec::log::Session session("tecs-" + name, log);
        return run();
      } catch (const std::exception& e) {
        tecs::exec::log::error("tecs {}: {}", name, e.what());
        return tecs::core::exit_code(tecs::apps::exit_status_of_error(e));
      }
    }
  }
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  return tecs::nodes::guarded_main("tecs", [&] { return run_main(argc, argv); });
}
