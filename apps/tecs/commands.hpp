#pragma once
// Sub-commands of the `tecs` command-line tool. Each registers itself on the CLI11 app and
// returns the exit status of its run.

#include <functional>

#include <CLI/CLI.hpp>

namespace tecs::apps {

using CommandRunner = std::function<int()>;

//! `tecs sim SCENARIO --out DIR`: the plant alone, no controller.
CommandRunner add_sim_command(CLI::App& app);

//! `tecs run SCENARIO --out DIR [--controller NAME]`: closed loop in one process.
CommandRunner add_run_command(CLI::App& app);

//! `tecs launch SCENARIO [--out DIR] [--without NODE]...`: the multi-process DDS stack.
CommandRunner add_launch_command(CLI::App& app);
//! `tecs swap`: hand a running stack's actuators to another reel controller.
CommandRunner add_swap_command(CLI::App& app);

//! `tecs analyze RUN [--out DIR]`: the paper's acceleration analysis of a run: figures and report.
CommandRunner add_analyze_command(CLI::App& app);

//! `tecs sweep SWEEP --out DIR` / `--slurm DIR` / `collect DIR` / `report DIR`: parametric sweeps.
CommandRunner add_sweep_command(CLI::App& app);

//! `tecs record --domain D --partition P --out FILE`: every topic to one MCAP file.
CommandRunner add_record_command(CLI::App& app);
//! `tecs export FILE --csv DIR`: every topic of a recording to CSV, decoded by its schemas.
CommandRunner add_export_command(CLI::App& app);
//! `tecs verify FILE --controller NAME`: replay the recorded telemetry into a controller, compare its commands.
CommandRunner add_verify_command(CLI::App& app);
//! `tecs bridge --domain D --partition P --port N`: a running stack live in Foxglove Studio.
CommandRunner add_bridge_command(CLI::App& app);
//! `tecs replay FILE`: publish recorded topics back on DDS.
CommandRunner add_replay_command(CLI::App& app);
//! `tecs config --host ADDRESS --peers ADDRESS...`: a Cyclone configuration for one host of a lab.
CommandRunner add_config_command(CLI::App& app);
CommandRunner add_contract_command(CLI::App& app);
CommandRunner add_conform_command(CLI::App& app);
//! `tecs security init DIR` / `add-node NAME`: the keystore DDS Security runs with.
CommandRunner add_security_command(CLI::App& app);

}  // namespace tecs::apps
