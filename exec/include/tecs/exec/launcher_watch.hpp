#pragma once
// A node that `tecs launch` started stops when its launcher is gone (killed, even by SIGKILL):
// the launcher names itself in each node's environment (TECS_LAUNCHER_PID), and the node asks
// the kernel for SIGTERM when its parent dies (PR_SET_PDEATHSIG), having checked that the
// launcher has not died already. SIGTERM then ends the run at a tick boundary with every file
// valid, as a Ctrl-C does (stop_signal.hpp). `tecs launch --detach` leaves the variable out: its
// nodes run on without it. A node started by hand has no such variable and watches nothing.

namespace tecs::exec {

//! The environment variable the launcher sets to its pid.
inline constexpr const char* kLauncherPidVariable = "TECS_LAUNCHER_PID";

//! Call before the process makes its threads. Returns whether it now watches its launcher;
//! raises SIGTERM at once when the launcher named has gone already.
bool stop_when_launcher_dies();

}  // namespace tecs::exec
