#include "tecs/nodes/stand_in_plant.hpp"

#include <thread>

#include "tecs/dds/topic_registry.hpp"

namespace tecs::nodes {

StandInPlant::StandInPlant(const dds::Domain& domain, std::int64_t ticks, std::int64_t control_period_ns, dds::TimeMode mode)
    : domain_(domain), run_control_(domain, ticks, control_period_ns, mode) {}

void StandInPlant::publish_scenario(std::span<const std::byte> recorded) {
  recorded_scenario_.emplace(domain_, dds::topic_info("tecs/Scenario"));
  recorded_scenario_->write(recorded);
  recorded_scenario_->flush();
}

void StandInPlant::publish_scenario(const core::Scenario& scenario, const std::string& yaml) {
  scenario_.emplace(domain_);
  scenario_->write(scenario, yaml);
}

void StandInPlant::start() { run_control_.write(0, 0, dds::RunState::running); }

bool StandInPlant::await_answer(const std::function<bool()>& answered, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
  while (!answered()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return true;
}

void StandInPlant::finish(std::int64_t tick, bool failed) {
  run_control_.write(tick, 0, failed ? dds::RunState::failed : dds::RunState::finished);
}

}  // namespace tecs::nodes
