#pragma once
// Starting a process, written once: the launcher's nodes, a controller `tecs swap` starts, the
// `ip` and `iptables` commands that make a run's hosts. posix_spawn with this process's
// environment; the program is argv[0], a path.

#include <string>
#include <vector>

#include <sys/types.h>

namespace tecs::launch {

struct SpawnOptions {
  bool new_session = false;              //!< its own session (it outlives the caller: tecs swap's controller)
  std::string output_file;               //!< its stdout and stderr appended to this file (empty: the caller's)
  std::vector<std::string> environment;  //!< NAME=VALUE set in its environment, beside this process's
};

//! Starts the program; throws std::runtime_error naming it and the reason when it cannot.
pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options = {});
//! Starts the program and waits for it; returns its wait status. Throws when the wait fails
//! (not for a signal's interruption).
int run_to_end(const std::vector<std::string>& argv);
//! The words of a command line, joined by spaces (what a user would type).
std::string command_line(const std::vector<std::string>& argv);
//! A signal's description: "Interrupt", "Killed".
std::string describe_signal(int signal);
//! A wait status as words: "exit status 3", "killed by signal 9 (Killed)".
std::string describe_wait_status(int status);

}  // namespace tecs::launch
