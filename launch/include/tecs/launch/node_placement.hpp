#pragma once
// Which CPUs each node of `tecs launch` runs on (passed to the node as --cpus).
//   --pin: the layout measured fastest for lockstep on two CPUs (bench/contract_bench.sh):
//          the plant and the recorder (the plant's recording thread, at nice 19) on the last
//          CPU, the reel controller and the crawler planner on the one before, the planner
//          under SCHED_BATCH (runs_in_background). A lockstep tick is a chain, the plant's
//          frame, the controller's command, the plant's step; the planner's guidance is needed
//          only at the next frame. Yielding to the controller, the planner plans while the
//          plant steps on the other CPU, off the chain (on the plant's CPU, or at the
//          controller's priority, it delays one link); the recording fills the plant's CPU
//          while the plant waits for the command.
//   --cpu NODE=LIST: a node's CPUs by hand (LIST: 1 or 0,1), over --pin's choice.
// Without either, every node goes where the OS puts it.

#include <map>
#include <string>
#include <vector>

namespace tecs::launch {

//! node -> CPU list ("1", "0,1"); nodes not named are absent. available: the CPUs the launcher
//! may use, lowest first. Throws std::runtime_error naming the bad --cpu entry.
std::map<std::string, std::string> node_placement(bool pin, const std::vector<std::string>& cpu_options, const std::vector<int>& available);

//! Whether `node` runs under SCHED_BATCH (its --sched-batch): the crawler planner with --pin.
bool runs_in_background(bool pin, const std::string& node);

}  // namespace tecs::launch
