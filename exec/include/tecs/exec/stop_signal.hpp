#pragma once
// SIGINT and SIGTERM ask the process to stop: a StopOnSignal installs the handlers for its
// lifetime (and clears an earlier request), the loops poll stop_requested() and end cleanly.
// One flag for the whole process, as a signal is.

#include <csignal>

namespace tecs::exec {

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
const volatile std::sig_atomic_t* stop_flag();

}  // namespace tecs::exec
