#pragma once
// Which CPUs each node of `tecs launch` runs on (passed to the node as --cpus).
//   --pin: the layout measured fastest for lockstep on two CPUs (bench/stack_bench.sh): the
//          plant and the crawler planner on the last CPU, the reel controller and the
//          recorder on the one before. The plant's two answers then come one from its own CPU
//          (that node runs while the plant waits) and one from the other CPU, in parallel.
//   --cpu NODE=LIST: a node's CPUs by hand (LIST: 1 or 0,1), over --pin's choice.
// Without either, every node goes where the OS puts it.

#include <map>
#include <string>
#include <vector>

namespace tecs::apps {

//! node -> CPU list ("1", "0,1"); nodes not named are absent. available: the CPUs the launcher
//! may use, lowest first. Throws std::runtime_error naming the bad --cpu entry.
std::map<std::string, std::string> node_placement(bool pin, const std::vector<std::string>& cpu_options, const std::vector<int>& available);

}  // namespace tecs::apps
