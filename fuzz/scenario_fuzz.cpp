// The scenario loader on any bytes: a Scenario, or a ScenarioError naming file, line, column
// and key. Any other exception, a crash, a hang or an allocation past libFuzzer's limit is a
// finding.
#include "fuzz_input.hpp"
#include "tecs/core/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tecs::core::parse_scenario(tecs::fuzz::as_text(data, size), "fuzz.yaml");
  } catch (const tecs::core::ScenarioError&) {
  }
  return 0;
}
