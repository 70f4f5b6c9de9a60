#include "tecs/exec/cpu_placement.hpp"

#include <sched.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace tecs::exec {

std::vector<int> available_cpus() { return cpus_of_thread(0); }

std::vector<int> cpus_of_thread(pid_t tid) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(tid, sizeof set, &set) != 0) {
    throw std::runtime_error("sched_getaffinity of thread " + std::to_string(tid) + ": " + std::generic_category().message(errno));
  }
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  }
  return cpus;
}

void run_on_cpus(const std::vector<int>& cpus, const std::string& option) {
  if (cpus.empty()) return;
  const std::vector<int> allowed = available_cpus();
  std::string allowed_text;
  for (int c : allowed) {
    if (!allowed_text.empty()) allowed_text += ',';
    allowed_text += std::to_string(c);
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) {
    bool ok = false;
    for (int a : allowed) ok = ok || a == c;
    if (!ok) {
      throw std::runtime_error(option + ": CPU " + std::to_string(c) + " is not available (this process may use CPUs " + allowed_text +
                               ")");
    }
    CPU_SET(c, &set);
  }
  if (sched_setaffinity(0, sizeof set, &set) != 0) {
    throw std::runtime_error(option + ": sched_setaffinity: " + std::generic_category().message(errno));
  }
}

void run_this_thread_on_cpus(const std::vector<int>& cpus, const std::string& option) {
  if (cpus.empty()) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) {
    if (c < 0 || c >= CPU_SETSIZE) throw std::runtime_error(option + ": CPU " + std::to_string(c) + " does not exist");
    CPU_SET(c, &set);
  }
  if (sched_setaffinity(0, sizeof set, &set) != 0) {
    throw std::runtime_error(option + ": sched_setaffinity: " + std::generic_category().message(errno));
  }
}

}  // namespace tecs::exec
