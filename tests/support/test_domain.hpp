#pragma once
// One private DDS domain and partition for a test process, loopback only (the built-in
// configuration): the domain from the process id and the clock, so that tests run at once
// (ctest -j2) do not hear each other. Made on first use, shared by the process's tests.
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "tecs/dds/domain.hpp"

namespace tecs::testing {

//! partition_prefix names the test's partition: PREFIX<pid>.
inline dds::Domain& private_test_domain(const std::string& partition_prefix) {
  static dds::Domain d(dds::domain_for_run(static_cast<std::uint64_t>(getpid()) * 7919ULL +
                                           static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count() % 7919)),
                       dds::default_config_xml(), partition_prefix + std::to_string(getpid()));
  return d;
}

}  // namespace tecs::testing
