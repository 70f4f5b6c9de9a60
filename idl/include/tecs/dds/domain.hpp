#pragma once
// A DDS domain joined with an explicit Cyclone configuration, and this process's participant
// in it. Every TECS run has its own domain id and its own partition, so runs never hear each
// other. The configuration is the loopback-only default (idl/cyclonedds-loopback.xml, built
// into the binaries) unless the user names another file. With DDS Security files, the
// participant authenticates, and every endpoint it creates must be allowed by its permissions.

#include <cstdint>
#include <optional>
#include <string>

#include "tecs/dds/entity.hpp"
#include "tecs/dds/participant_security.hpp"

namespace tecs::dds {

//! The loopback-only default configuration (the text of idl/cyclonedds-loopback.xml).
const std::string& default_config_xml();

//! The configuration to use: the file's text when a path is given (throws naming the path
//! when it cannot be read), else the default.
std::string load_config(const std::optional<std::string>& path);

//! Domain ids 1..230 are used; a run picks one from its own id (e.g. the launcher's pid).
std::uint32_t domain_for_run(std::uint64_t run_id);

class Domain {
 public:
  Domain(std::uint32_t domain_id, const std::string& config_xml, std::string partition,
         std::optional<ParticipantSecurity> security = std::nullopt);
  dds_entity_t participant() const { return participant_.get(); }
  const std::optional<ParticipantSecurity>& security() const { return security_; }
  //! ret when it is an entity; else throws DdsError("WHAT TOPIC: ..."), and when DDS Security
  //! refused it, names the node and its permissions file (what: "publish", "subscribe to").
  dds_entity_t check_endpoint(dds_entity_t ret, const std::string& what, const std::string& topic) const;
  std::uint32_t id() const { return id_; }
  const std::string& partition() const { return partition_; }

 private:
  std::uint32_t id_;
  std::string partition_;
  std::optional<ParticipantSecurity> security_;
  Entity domain_;
  Entity participant_;
};

}  // namespace tecs::dds
