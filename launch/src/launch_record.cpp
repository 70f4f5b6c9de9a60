#include "tecs/launch/launch_record.hpp"

#include "tecs/core/text_file.hpp"
#include "tecs/exec/log.hpp"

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

void LaunchRecord::save() {
  try {
    core::write_text_file_atomically(file_, json_.dump(2) + "\n");
  } catch (const std::exception& e) {
    // A full disk: the supervision goes on (its nodes run), the last whole launch.json stays,
    // and the launch ends saying so. Logged once.
    if (!failure_) exec::log::error("{}", e.what());
    failure_ = e.what();
  }
}

}  // namespace tecs::launch
