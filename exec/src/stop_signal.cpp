#include "tecs/exec/stop_signal.hpp"

namespace tecs::exec {

namespace {
StopFlag g_signal{0};
void on_signal(int s) { g_signal.store(s, std::memory_order_relaxed); }

// After the run: the first signal is noted and let pass (the teardown goes on to its files and
// its exit status); a second (SIGINT or SIGTERM) has its default action (a user's second Ctrl-C, a
// supervisor's next step). Only async-signal-safe calls: signal and raise.
std::atomic<int> g_late_signals{0};
void on_late_signal(int s) {
  g_signal.store(s, std::memory_order_relaxed);
  if (g_late_signals.fetch_add(1, std::memory_order_relaxed) == 0) return;
  std::signal(s, SIG_DFL);
  std::raise(s);
}
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may touch only a lock-free atomic");

void put_back(int signal, void (*previous)(int)) {
  const bool earlier_handler = previous != SIG_ERR && previous != SIG_DFL && previous != on_late_signal;
  std::signal(signal, earlier_handler ? previous : on_late_signal);
}
}  // namespace

StopOnSignal::StopOnSignal() {
  g_signal = 0;
  previous_int_ = std::signal(SIGINT, on_signal);
  previous_term_ = std::signal(SIGTERM, on_signal);
}

// An earlier handler comes back; the default action does not at once: one SIGTERM that comes
// after the run has ended (a launcher's death seen by every node at once, one of them already
// past its last tick) must not kill a node in its teardown, between its last files and its exit
// status; a second one does (a teardown that hangs can still be ended without SIGKILL).
StopOnSignal::~StopOnSignal() {
  g_late_signals = 0;
  put_back(SIGINT, previous_int_);
  put_back(SIGTERM, previous_term_);
}

bool stop_requested() { return g_signal.load(std::memory_order_relaxed) != 0; }
int stop_signal() { return g_signal.load(std::memory_order_relaxed); }
const StopFlag* stop_flag() { return &g_signal; }

void request_stop() {
  int none = 0;
  g_signal.compare_exchange_strong(none, kStopAskedByTheNode, std::memory_order_relaxed);
}

}  // namespace tecs::exec
