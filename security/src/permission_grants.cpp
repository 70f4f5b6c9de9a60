#include "tecs/security/permission_grants.hpp"

#include <ctime>
#include <sstream>

namespace tecs::security {

namespace {

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

// The text between <tag> and </tag> from `from` in text (empty if there is none before `end`).
std::string element(const std::string& text, const std::string& tag, std::size_t from, std::size_t end) {
  const std::string open = "<" + tag + ">";
  const std::size_t a = text.find(open, from);
  if (a == std::string::npos || a >= end) return {};
  const std::size_t b = text.find("</" + tag + ">", a);
  if (b == std::string::npos || b > end) return {};
  return text.substr(a + open.size(), b - a - open.size());
}

void topics_block(std::ostringstream& x, const char* what, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  x << "        <" << what << ">\n          <topics>";
  for (const std::string& t : topics) x << "<topic>" << t << "</topic>";
  x << "</topics>\n          <partitions><partition>*</partition></partitions>\n        </" << what << ">\n";
}

}  // namespace

std::string grant_time(std::int64_t seconds) {
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

std::string node_subject(const std::string& node) { return "CN=" + node + ",O=TECS"; }

std::string governance_xml() {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n    <domain_rule>\n      "
    << kDomains
    << "\n"
       "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "      <enable_join_access_control>true</enable_join_access_control>\n"
       "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
       "      <topic_access_rules>\n        <topic_rule>\n"
       "          <topic_expression>*</topic_expression>\n"
       "          <enable_discovery_protection>true</enable_discovery_protection>\n"
       "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "          <enable_read_access_control>true</enable_read_access_control>\n"
       "          <enable_write_access_control>true</enable_write_access_control>\n"
       "          <metadata_protection_kind>SIGN</metadata_protection_kind>\n"
       "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
       "        </topic_rule>\n      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return x.str();
}

std::string permissions_xml(const NodeGrant& g, const std::string& not_before, const std::string& not_after) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n    <grant name=\"tecs-"
    << g.node << "\">\n      <subject_name>" << node_subject(g.node) << "</subject_name>\n      <validity><not_before>" << not_before
    << "</not_before><not_after>" << not_after << "</not_after></validity>\n";
  if (!g.publish.empty() || !g.subscribe.empty()) {
    x << "      <allow_rule>\n        " << kDomains << "\n";
    topics_block(x, "publish", g.publish);
    topics_block(x, "subscribe", g.subscribe);
    x << "      </allow_rule>\n";
  }
  x << "      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return x.str();
}

std::vector<GrantValidity> grant_validities(const std::string& text) {
  std::vector<GrantValidity> grants;
  for (std::size_t at = text.find("<grant"); at != std::string::npos; at = text.find("<grant", at + 1)) {
    const std::size_t end = text.find("</grant>", at);
    if (end == std::string::npos) break;
    grants.push_back({element(text, "subject_name", at, end), element(text, "not_before", at, end), element(text, "not_after", at, end)});
  }
  return grants;
}

}  // namespace tecs::security
