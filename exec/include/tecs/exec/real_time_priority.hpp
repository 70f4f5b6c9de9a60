#pragma once
// Real-time scheduling of a node process: `--rt-priority N` puts the process under SCHED_FIFO at
// priority N (1-99), the thread that asks and every thread it starts after, so DDS's receive
// threads too: a node's answer runs on one of them (docs/dds.md, threads). Such a thread is not
// preempted by ordinary (SCHED_OTHER) work, a CPU hog say. Call it before the DDS domain is
// created. Needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least N.

#include <string>

namespace tecs::exec {

//! Lowest and highest SCHED_FIFO priority accepted.
inline constexpr int kMinRtPriority = 1;
inline constexpr int kMaxRtPriority = 99;

//! Runs this process under SCHED_FIFO at `priority` (0: leaves it as it is). Throws
//! std::runtime_error naming `option`, the priority and what the system says when refused.
//! Not real-time safe (call it before the DDS domain and the rate group exist).
void run_at_rt_priority(int priority, const std::string& option = "--rt-priority");

//! Runs this process under SCHED_BATCH (`on` false: leaves it as it is): the same fair share of
//! the CPU as any ordinary process, but it never preempts a task that wakes. On a CPU it shares,
//! the other node's answer then goes first and this one's work fills the time that node waits
//! (`tecs launch --pin` gives it to the crawler planner, whose guidance is needed a tick later
//! than the reel controller's command). Unlike SCHED_IDLE it cannot be starved by other work.
//! Throws std::runtime_error naming `option` when refused. Not real-time safe (call it before the
//! DDS domain exists).
void run_in_background(bool on, const std::string& option = "--sched-batch");
//! Whether run_in_background put this process under SCHED_BATCH, for the node to log.
bool announced_background();

//! True when the calling thread runs under a real-time policy (SCHED_FIFO or SCHED_RR). A
//! system call: not for the cycle (the deadline wait asks it once per thread).
bool running_real_time();
//! The SCHED_FIFO priority run_at_rt_priority set (0: none), for the node to log.
int announced_rt_priority();

//! The calling thread's scheduling, as rate_group.json reports it: "SCHED_FIFO 20", "SCHED_OTHER".
//! Not real-time safe (makes a string).
std::string scheduling_of_this_thread();

}  // namespace tecs::exec
