#include <string>

#include "paper_reel_controller.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/controllers/reel_controller.hpp"

namespace tecs::controllers {

std::unique_ptr<ReelController> make_passive_reel_controller();
std::unique_ptr<ReelController> make_no_reel_controller();

std::vector<std::string> reel_controller_names() { return {"paper", "passive", "none"}; }

std::unique_ptr<ReelController> make_reel_controller(const std::string& name) {
  if (name == "paper") return std::make_unique<PaperReelController>();
  if (name == "passive") return make_passive_reel_controller();
  if (name == "none") return make_no_reel_controller();
  std::string known;
  for (const auto& n : reel_controller_names()) known += (known.empty() ? "" : ", ") + n;
  throw UnknownImplementation("unknown reel controller '" + name + "' (known: " + known + ")");
}

}  // namespace tecs::controllers
