#include "tecs/launch/spawn.hpp"
#include <cerrno>

#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <spawn.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace tecs::launch {

// glibc's sigdescr_np, which, unlike strsignal, keeps no buffer that another thread could
// overwrite.
std::string describe_signal(int signal) {
  const char* text = sigdescr_np(signal);
  return text != nullptr ? text : "signal " + std::to_string(signal);
}

pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& options) {
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (options.new_session) posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (!options.output_file.empty()) {
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, options.output_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  }
  std::vector<char*> env;
  for (const auto& e : options.environment) env.push_back(const_cast<char*>(e.c_str()));
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  env.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &files, &attr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::generic_category().message(rc));
  return pid;
}

int run_to_end(const std::vector<std::string>& argv) {
  const pid_t pid = spawn(argv);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    // Only a signal may interrupt the wait; any other error (ECHILD: someone else reaped it)
    // would repeat for ever.
    if (errno != EINTR) throw std::runtime_error("waiting for '" + command_line(argv) + "': " + std::generic_category().message(errno));
  }
  return status;
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

std::string describe_wait_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" + describe_signal(WTERMSIG(status)) + ")";
  return "status " + std::to_string(status);
}

}  // namespace tecs::launch
