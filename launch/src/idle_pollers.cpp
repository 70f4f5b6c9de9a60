#include "tecs/launch/idle_pollers.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstring>
#include <future>
#include <stdexcept>
#include <string>
#include <system_error>

#include "tecs/exec/cpu_placement.hpp"

namespace tecs::launch {

namespace {

// Pins the calling thread to `cpu` and puts it at SCHED_IDLE; "" or what failed.
std::string become_idle_poller(int cpu) {
  try {
    exec::run_on_cpus({cpu}, "--idle-poll");  // the calling thread only: it is not the first
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  sched_param p{};
  if (const int rc = pthread_setschedparam(pthread_self(), SCHED_IDLE, &p); rc != 0) {
    return "--idle-poll: CPU " + std::to_string(cpu) + ": SCHED_IDLE: " + std::generic_category().message(rc);
  }
  pthread_setname_np(pthread_self(), "tecs-idle-poll");
  return "";
}

// One turn of the spin: a hint to the CPU that this is a busy-wait.
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

IdlePollers::IdlePollers(const std::vector<int>& cpus) {
  for (const int cpu : cpus) {
    std::promise<std::string> started;
    std::future<std::string> result = started.get_future();
    threads_.emplace_back([this, cpu, started = std::move(started)]() mutable {
      const std::string error = become_idle_poller(cpu);
      started.set_value(error);
      if (!error.empty()) return;
      while (!stop_.load(std::memory_order_relaxed)) spin_pause();
    });
    if (const std::string error = result.get(); !error.empty()) {
      stop();
      throw std::runtime_error(error);
    }
  }
}

IdlePollers::~IdlePollers() { stop(); }

void IdlePollers::stop() {
  stop_.store(true);
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

}  // namespace tecs::launch
