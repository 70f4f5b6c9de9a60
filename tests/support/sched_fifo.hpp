#pragma once
// Whether this test process may use SCHED_FIFO (CAP_SYS_NICE, or an RLIMIT_RTPRIO above 0):
// asked by a thread of its own, which ends at once, so the test process keeps its policy.
#include <pthread.h>
#include <sched.h>

#include <thread>

namespace tecs::testing {

inline bool may_use_sched_fifo() {
  bool permitted = false;
  std::thread probe([&permitted] {
    sched_param p{};
    p.sched_priority = 1;
    permitted = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  });
  probe.join();
  return permitted;
}

}  // namespace tecs::testing
