#include "tecs/core/signals.hpp"

namespace tecs::core {

std::size_t reference_body_index(const Scenario& scenario) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < scenario.bodies.size(); ++i) {
    if (scenario.bodies[i].mass_kg > scenario.bodies[best].mass_kg) best = i;
  }
  return best;
}

}  // namespace tecs::core
