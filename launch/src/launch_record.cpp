#include "tecs/launch/launch_record.hpp"

#include "tecs/core/text_file.hpp"

namespace tecs::launch {

LaunchRecord::LaunchRecord(const LaunchPlan& plan, const LaunchOptions& opt) : file_(plan.out / "launch.json") {
  json_ = {{"scenario", plan.scenario_file},
           {"domain", plan.domain},
           {"partition", plan.partition},
           {"mode", std::string(dds::to_string(plan.mode))}};
  if (!plan.cpus.empty()) json_["cpus"] = plan.cpus;
  if (opt.rt_priority != 0) json_["rt_priority"] = opt.rt_priority;
  if (!plan.keystore.empty()) json_["secure"] = plan.keystore;
}

void LaunchRecord::save() const { core::write_text_file_atomically(file_, json_.dump(2) + "\n"); }

}  // namespace tecs::launch
