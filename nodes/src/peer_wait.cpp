#include "tecs/nodes/peer_wait.hpp"

#include <thread>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/stop_signal.hpp"

namespace tecs::nodes {

PeerWait wait_for_peers(const std::function<std::string()>& missing, double timeout_s, std::chrono::milliseconds poll,
                        const std::function<void()>& each_poll) {
  const std::int64_t deadline = exec::monotonic_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
  while (!missing().empty()) {
    if (exec::stop_requested()) return PeerWait::stopped;
    if (exec::monotonic_ns() > deadline) return PeerWait::timed_out;
    if (each_poll) each_poll();
    std::this_thread::sleep_for(poll);
  }
  return PeerWait::matched;
}

}  // namespace tecs::nodes
