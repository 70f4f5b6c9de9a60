#pragma once
// CPU placement of a node process: `--cpus 0,1` restricts the process (the thread that asks and
// every thread it starts after, so DDS's threads too) to those CPUs, as a flight computer's
// rate groups are given their cores. Call it before the DDS domain is created.

#include <sys/types.h>

#include <string>
#include <vector>

namespace tecs::exec {

//! Restricts this process to `cpus` (none: leaves it as it is). Throws std::runtime_error naming
//! `option` and the CPUs this process may use when one is not among them. Not real-time safe
//! (system calls; call it before the rate group starts).
void run_on_cpus(const std::vector<int>& cpus, const std::string& option = "--cpus");

//! Moves the calling thread alone onto `cpus` (none: leaves it), which may lie outside what the
//! process was restricted to (a helper thread of a pinned node, on another core). Throws
//! std::runtime_error naming `option` when the kernel refuses. Not real-time safe.
void run_this_thread_on_cpus(const std::vector<int>& cpus, const std::string& option);

//! The CPUs this process may run on, lowest first. Not real-time safe.
std::vector<int> available_cpus();

//! The CPUs thread `tid` may run on, lowest first (0: the calling thread). Not real-time safe.
std::vector<int> cpus_of_thread(pid_t tid);

}  // namespace tecs::exec
