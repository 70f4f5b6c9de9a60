#include "tecs/exec/launcher_watch.hpp"

#include <csignal>
#include <cstdlib>
#include <string>

#include <sys/prctl.h>
#include <unistd.h>

namespace tecs::exec {

bool stop_when_launcher_dies() {
  const char* named = std::getenv(kLauncherPidVariable);  // NOLINT(concurrency-mt-unsafe): at start-up, one thread
  if (named == nullptr || *named == '\0') return false;
  pid_t launcher = 0;
  try {
    launcher = static_cast<pid_t>(std::stol(named));
  } catch (const std::exception&) {
    return false;
  }
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) return false;
  // The launcher may have died between starting this process and the call above.
  if (getppid() != launcher) raise(SIGTERM);
  return true;
}

}  // namespace tecs::exec
