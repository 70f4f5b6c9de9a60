#pragma once
// The exit status of a command that ended with an exception (core::ExitStatus's table): input
// refused — an option, a scenario, a file, a name no implementation has, a run folder that is
// not one, a keystore that is not one or lacks the identity — is bad input (2); anything else
// is a failure (1).

#include <exception>

#include "tecs/core/run_result.hpp"

namespace tecs::apps {

core::ExitStatus exit_status_of_error(const std::exception& error);

}  // namespace tecs::apps
