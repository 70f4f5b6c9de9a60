#pragma once
// `tecs launch --idle-poll`: one thread per CPU, pinned to it, at the lowest priority there is
// (SCHED_IDLE), that spins for as long as the launch runs. Any other work on that CPU, a node's
// included, takes the CPU from it at once; what it changes is that the CPU never goes idle.
// On this VM an idle vCPU halts and the host deschedules it, and a timer or a datagram that
// wakes it then waits for the host: that, not our code, is where real time's late commands
// and stalls of several ms came from (docs/dds.md, real time). It is the user-space twin of
// the kernel's `idle=poll`, and costs every CPU it runs on, all the time: a bench's choice, off
// by default. In lockstep it slows the loop (docs/dds.md, speed), so the launcher refuses it there.

#include <atomic>
#include <thread>
#include <vector>

namespace tecs::launch {

class IdlePollers {
 public:
  //! Starts a poller on each of `cpus`; throws std::runtime_error naming the CPU and the
  //! system's reason when one cannot be pinned or put at idle priority (none is left running).
  explicit IdlePollers(const std::vector<int>& cpus);
  //! Stops and joins every poller.
  ~IdlePollers();
  IdlePollers(const IdlePollers&) = delete;
  IdlePollers& operator=(const IdlePollers&) = delete;

 private:
  void stop();
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

}  // namespace tecs::launch
