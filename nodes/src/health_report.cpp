#include "tecs/nodes/health_report.hpp"

#include <fstream>
#include <stdexcept>

#include "tecs/core/text_file.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/real_time_priority.hpp"

namespace tecs::nodes {

nlohmann::json health_json(const std::string& node, dds::TimeMode mode, std::int64_t period_ns, const exec::RateGroupHealth& h,
                           const exec::PeriodErrorHistogram* errors) {
  nlohmann::json j = {{"node", node},
                      {"mode", std::string(dds::to_string(mode))},
                      {"period_ns", period_ns},
                      {"cycles", h.cycles},
                      {"slips", h.slips},
                      {"max_cycle_ns", h.max_cycle_ns},
                      {"late_inputs", h.late_inputs},
                      {"held_commands", h.held_commands},
                      {"refused_inputs", h.refused_inputs},
                      {"scheduling", exec::scheduling_of_this_thread()}};
  if (errors && errors->count() > 0) {
    // Median and p99 to within 1/128 (exact below 128 ns), minimum and maximum exact.
    j["period_error_ns"] = {
        {"median", errors->quantile(0.5)}, {"p99", errors->quantile(0.99)}, {"max", errors->max()}, {"min", errors->min()}};
  }
  return j;
}

bool write_health_report(const std::string& path, const nlohmann::json& report) {
  if (path.empty()) return true;
  try {
    core::write_text_file_atomically(path, report.dump(2) + "\n");  // whole or not at all
    return true;
  } catch (const std::exception& e) {  // a full disk: said, and the node's exit status says data was lost
    exec::log::error("{}", e.what());
    return false;
  }
}

}  // namespace tecs::nodes
