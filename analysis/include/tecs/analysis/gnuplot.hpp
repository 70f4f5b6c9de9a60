#pragma once
// Runs gnuplot on a script as a child process (fork + execvp, no shell): in the script's own
// folder, stdin from /dev/null, stdout and stderr to SCRIPT.log beside it. Gnuplot not being
// there, being killed, or exiting non-zero is an error that names the program, the script,
// the exit status and the log's last lines.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tecs::analysis {

class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Runs `program script` (program looked up in PATH unless it holds a '/'). Returns the log's path.
std::filesystem::path run_gnuplot(const std::string& program, const std::filesystem::path& script);

//! run_gnuplot, then checks that the script made `png` and that it is not empty (a GnuplotError
//! naming the script and its log otherwise).
void plot_figure(const std::string& program, const std::filesystem::path& script, const std::filesystem::path& png);

}  // namespace tecs::analysis
