#include "tecs/analysis/gnuplot.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <system_error>

namespace tecs::analysis {

namespace fs = std::filesystem;

namespace {
std::string log_tail(const fs::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string tail;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) tail += "\n  " + all[i];
  return tail.empty() ? " (nothing)" : tail;
}

// Everything it uses is prepared before the fork: the child only makes system calls.
[[noreturn]] void child(const char* dir, const char* log, char* const* argv, int error_fd) {
  int err = 0;
  const int in = ::open("/dev/null", O_RDONLY);
  const int out = ::open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0 || ::chdir(dir) != 0) {
    err = errno;
  } else {
    ::execvp(argv[0], argv);
    err = errno;
  }
  // Tell the parent why, through the close-on-exec pipe (which exec would have closed).
  [[maybe_unused]] const auto n = ::write(error_fd, &err, sizeof err);
  ::_exit(127);
}
}  // namespace

fs::path run_gnuplot(const std::string& program, const fs::path& script) {
  const fs::path abs = fs::absolute(script);
  const fs::path dir = abs.parent_path();
  fs::path log = fs::path(abs).replace_extension(".log");
  std::string program_arg = program, script_arg = abs.filename().string();
  std::vector<char*> argv = {program_arg.data(), script_arg.data(), nullptr};
  int pipe_fd[2];
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0)
    throw GnuplotError(std::string("cannot run gnuplot: pipe: ") + std::generic_category().message(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(pipe_fd[0]);
    ::close(pipe_fd[1]);
    throw GnuplotError(std::string("cannot run gnuplot: fork: ") + std::generic_category().message(e));
  }
  if (pid == 0) child(dir.c_str(), log.c_str(), argv.data(), pipe_fd[1]);
  ::close(pipe_fd[1]);
  int exec_errno = 0;
  ssize_t got;
  do {
    got = ::read(pipe_fd[0], &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);
  ::close(pipe_fd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw GnuplotError(std::string("waiting for gnuplot: ") + std::generic_category().message(errno));
  }
  const std::string what = "gnuplot (\"" + program + "\") on " + abs.string();
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    throw GnuplotError("cannot run " + what + ": " + std::generic_category().message(exec_errno) +
                       " (install the Debian package gnuplot-nox, or name the program with --gnuplot PATH)");
  }
  if (WIFSIGNALED(status)) {
    throw GnuplotError(what + " was killed by signal " + std::to_string(WTERMSIG(status)) + "; its log " + log.string() +
                       " ends:" + log_tail(log, 10));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw GnuplotError(what + " failed with exit status " + std::to_string(WEXITSTATUS(status)) + "; its log " + log.string() +
                       " ends:" + log_tail(log, 10));
  }
  return log;
}

void plot_figure(const std::string& program, const fs::path& script, const fs::path& png) {
  const fs::path log = run_gnuplot(program, script);
  std::error_code ec;
  const auto size = fs::file_size(png, ec);
  if (ec || size == 0)
    throw GnuplotError("gnuplot exited 0 on " + script.string() + " but made no " + png.string() + " (see " + log.string() + ")");
}

}  // namespace tecs::analysis
