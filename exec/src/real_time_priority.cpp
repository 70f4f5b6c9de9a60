#include "tecs/exec/real_time_priority.hpp"

#include <sched.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace tecs::exec {

namespace {
int g_announced_priority = 0;
bool g_announced_background = false;
}  // namespace

void run_at_rt_priority(int priority, const std::string& option) {
  if (priority == 0) return;
  const std::string what = option + " " + std::to_string(priority);
  if (priority < kMinRtPriority || priority > kMaxRtPriority) {
    throw std::runtime_error(what + ": a SCHED_FIFO priority is " + std::to_string(kMinRtPriority) + " to " +
                             std::to_string(kMaxRtPriority));
  }
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
    const int error = errno;
    std::string why = std::string("sched_setscheduler(SCHED_FIFO): ") + std::generic_category().message(error);
    if (error == EPERM) {
      rlimit limit{};
      getrlimit(RLIMIT_RTPRIO, &limit);
      why += " (needs CAP_SYS_NICE, or an RLIMIT_RTPRIO of at least " + std::to_string(priority) + "; this process has " +
             (limit.rlim_cur == RLIM_INFINITY ? std::string("unlimited") : std::to_string(limit.rlim_cur)) +
             ": see `ulimit -r`, or run without --rt-priority)";
    }
    throw std::runtime_error(what + ": " + why);
  }
  // Said once the node's log is up (this runs while its command line is parsed).
  g_announced_priority = priority;
}

void run_in_background(bool on, const std::string& option) {
  if (!on) return;
  sched_param p{};
  if (sched_setscheduler(0, SCHED_BATCH, &p) != 0) {
    throw std::runtime_error(option + ": sched_setscheduler(SCHED_BATCH): " + std::generic_category().message(errno));
  }
  g_announced_background = true;  // said once the node's log is up, as the priority
}

bool announced_background() { return g_announced_background; }

int announced_rt_priority() { return g_announced_priority; }

bool running_real_time() {
  const int policy = sched_getscheduler(0);
  return policy == SCHED_FIFO || policy == SCHED_RR;
}

std::string scheduling_of_this_thread() {
  const int policy = sched_getscheduler(0);
  sched_param p{};
  sched_getparam(0, &p);
  switch (policy) {
    case SCHED_FIFO:
      return "SCHED_FIFO " + std::to_string(p.sched_priority);
    case SCHED_RR:
      return "SCHED_RR " + std::to_string(p.sched_priority);
    case SCHED_OTHER:
      return "SCHED_OTHER";
    case SCHED_BATCH:
      return "SCHED_BATCH";
    case SCHED_IDLE:
      return "SCHED_IDLE";
    default:
      return "policy " + std::to_string(policy);
  }
}

}  // namespace tecs::exec
