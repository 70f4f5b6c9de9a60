#include "tecs/exec/stop_signal.hpp"

namespace tecs::exec {

namespace {
StopFlag g_signal{0};
void on_signal(int s) { g_signal.store(s, std::memory_order_relaxed); }
}  // namespace

StopOnSignal::StopOnSignal() {
  g_signal = 0;
  previous_int_ = std::signal(SIGINT, on_signal);
  previous_term_ = std::signal(SIGTERM, on_signal);
}

// An earlier handler comes back; the default action does not: a SIGTERM that comes after the
// run has ended (a launcher's death seen by every node at once, one of them already past its
// last tick) must not kill a node in its teardown, between its last files and its exit status.
StopOnSignal::~StopOnSignal() {
  if (previous_int_ != SIG_ERR && previous_int_ != SIG_DFL) std::signal(SIGINT, previous_int_);
  if (previous_term_ != SIG_ERR && previous_term_ != SIG_DFL) std::signal(SIGTERM, previous_term_);
}

bool stop_requested() { return g_signal.load(std::memory_order_relaxed) != 0; }
int stop_signal() { return g_signal.load(std::memory_order_relaxed); }
const StopFlag* stop_flag() { return &g_signal; }

void request_stop() {
  int none = 0;
  g_signal.compare_exchange_strong(none, kStopAskedByTheNode, std::memory_order_relaxed);
}

}  // namespace tecs::exec
