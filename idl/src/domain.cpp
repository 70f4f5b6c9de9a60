#include "tecs/dds/domain.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>
#include <utility>

#include "loopback_config.hpp"
#include "tecs/dds/dds_error.hpp"

namespace tecs::dds {

const std::string& default_config_xml() {
  static const std::string xml(kLoopbackConfigXml);
  return xml;
}

std::string load_config(const std::optional<std::string>& path) {
  if (!path) return default_config_xml();
  std::ifstream in(*path);
  if (!in) throw DdsError("cannot read DDS configuration " + *path + ": " + std::generic_category().message(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint32_t domain_for_run(std::uint64_t run_id) { return static_cast<std::uint32_t>(1 + run_id % 230); }

namespace {

std::string file_uri(const std::string& path) { return "file:" + path; }

// The participant's DDS Security properties (DDS Security 1.1, 9.3.1 and 9.4.1; Cyclone's
// built-in plugins by their library and entry-point names).
using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;

QosPtr security_qos(const ParticipantSecurity& s) {
  QosPtr q(dds_create_qos(), &dds_delete_qos);
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", "dds_security_auth"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", "dds_security_crypto"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", "dds_security_ac"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", file_uri(s.identity_ca)},
      {"dds.sec.auth.identity_certificate", file_uri(s.identity_certificate)},
      {"dds.sec.auth.private_key", file_uri(s.private_key)},
      {"dds.sec.access.permissions_ca", file_uri(s.permissions_ca)},
      {"dds.sec.access.governance", file_uri(s.governance)},
      {"dds.sec.access.permissions", file_uri(s.permissions)},
  };
  for (const auto& [name, value] : props) dds_qset_prop(q.get(), name, value.c_str());
  return q;
}

}  // namespace

Domain::Domain(std::uint32_t domain_id, const std::string& config_xml, std::string partition, std::optional<ParticipantSecurity> security)
    : id_(domain_id), partition_(std::move(partition)), security_(std::move(security)) {
  const dds_entity_t d = dds_create_domain(domain_id, config_xml.c_str());
  if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET) {
    check(d, "dds_create_domain " + std::to_string(domain_id) + " (check the DDS configuration)");
  }
  if (d > 0) domain_ = Entity(d);
  if (!security_) {
    participant_ =
        Entity(check(dds_create_participant(domain_id, nullptr, nullptr), "dds_create_participant on domain " + std::to_string(domain_id)));
    return;
  }
  const QosPtr qos = security_qos(*security_);
  participant_ = Entity(check(dds_create_participant(domain_id, qos.get(), nullptr),
                              "dds_create_participant on domain " + std::to_string(domain_id) + " with the DDS Security identity of " +
                                  security_->node + " (certificate " + security_->identity_certificate + ", permissions " +
                                  security_->permissions + ")"));
}

dds_entity_t Domain::check_endpoint(dds_entity_t ret, const std::string& what, const std::string& topic) const {
  if (ret >= 0) return ret;
  if (ret == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY && security_) {
    throw DdsError(security_->node + " may not " + what + " " + topic + ": its DDS Security permissions " + security_->permissions +
                   " do not allow it (tecs security add-node, docs/dds.md Security)");
  }
  return check(ret, "cannot " + what + " " + topic);
}

}  // namespace tecs::dds
