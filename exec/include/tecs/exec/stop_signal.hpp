#pragma once
// SIGINT and SIGTERM ask the process to stop: a StopOnSignal installs the handlers (and clears
// an earlier request), the loops poll stop_requested() and end cleanly. Its end puts back an
// earlier handler but not at once the default action: the first signal during a node's
// teardown only sets the flag, so a node that ended its run is not killed between its last
// files and its exit; a second one has the default action (a teardown that hangs still ends).
// One flag for the whole process, as a signal is.

#include <atomic>
#include <csignal>

namespace tecs::exec {

//! A stop request, set by a signal handler or by another thread, read by the loops: a lock-free
//! atomic, which a signal handler may store to and which another thread may read without a data
//! race (a volatile sig_atomic_t is safe only within one thread and its handlers: ThreadSanitizer
//! found the rate group's spin reading one that another thread set).
using StopFlag = std::atomic<int>;
static_assert(StopFlag::is_always_lock_free, "a signal handler may store only to a lock-free atomic");

class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

//! Whether SIGINT or SIGTERM came since the StopOnSignal was made.
bool stop_requested();
//! The signal that asked (SIGINT or SIGTERM), 0 if none.
int stop_signal();
//! The flag itself, for code that is handed a pointer to it (non-zero: stop).
const StopFlag* stop_flag();

//! What stop_signal() says when no signal came but a part of the node asked its loops to end
//! the run at the next tick boundary (request_stop: its recording cannot write, say).
inline constexpr int kStopAskedByTheNode = -1;
//! Asks the loops to stop as a signal would (any thread; lock-free); a signal's number stays.
void request_stop();

}  // namespace tecs::exec
