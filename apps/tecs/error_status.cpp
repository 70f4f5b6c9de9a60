#include "error_status.hpp"

#include <stdexcept>

#include "tecs/analysis/run_data.hpp"
#include "tecs/controllers/control_error.hpp"
#include "tecs/core/text_file.hpp"
#include "tecs/core/yaml_reader.hpp"
#include "tecs/security/openssl.hpp"
#include "tecs/sweep/case_scenario.hpp"

namespace tecs::apps {

namespace {
template <class Error>
bool is(const std::exception& e) {
  return dynamic_cast<const Error*>(&e) != nullptr;
}
}  // namespace

core::ExitStatus exit_status_of_error(const std::exception& error) {
  const bool input = is<std::invalid_argument>(error) || is<core::YamlError>(error) || is<core::FileError>(error) ||
                     is<controllers::UnknownImplementation>(error) || is<sweep::SettingError>(error) || is<analysis::RunDataError>(error) ||
                     is<security::SecurityError>(error);
  return input ? core::ExitStatus::bad_input : core::ExitStatus::failed;
}

}  // namespace tecs::apps
