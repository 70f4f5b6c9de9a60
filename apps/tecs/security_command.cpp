// `tecs security init DIR` and `tecs security add-node NAME --keystore DIR ...`: the keystore
// DDS Security runs with (security/, docs/dds.md Security). `tecs launch --secure DIR` and
// every node's --secure use it.
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/security/keystore.hpp"
#include "tecs/security/openssl.hpp"

namespace tecs::apps {

namespace {

namespace fs = std::filesystem;

struct SecurityOptions {
  std::string dir;
  std::string node;
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
  int days = 3650;
  std::string valid_from;  //!< "YYYY-MM-DD" or "YYYY-MM-DDTHH:MM:SS", UTC; empty: an hour ago
};

// Seconds since the epoch of a UTC date (and time); throws naming the option.
std::int64_t parse_utc(const std::string& text) {
  std::tm tm{};
  const char* end = strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm);
  if (!end || *end) {
    tm = {};
    end = strptime(text.c_str(), "%Y-%m-%d", &tm);
  }
  if (!end || *end) throw std::invalid_argument("--valid-from " + text + ": not a UTC date YYYY-MM-DD or YYYY-MM-DDTHH:MM:SS");
  return static_cast<std::int64_t>(timegm(&tm));
}

security::Validity validity_of(const SecurityOptions& o) {
  return security::Validity{o.valid_from.empty() ? 0 : parse_utc(o.valid_from), o.days};
}

void add_validity_options(CLI::App& cmd, SecurityOptions& o) {
  cmd.add_option("--days", o.days, "Days the certificates and permissions are valid")->check(CLI::Range(1, 36500))->capture_default_str();
  cmd.add_option("--valid-from", o.valid_from, "UTC date they are valid from, YYYY-MM-DD[THH:MM:SS] (default: an hour ago)");
}

int run_init(const SecurityOptions& o) {
  security::init_keystore(o.dir, validity_of(o));
  std::string nodes;
  for (const auto& g : security::tecs_node_grants()) nodes += (nodes.empty() ? "" : ", ") + g.node;
  exec::say("tecs security init: wrote keystore {}: identity and permissions CAs, governance, and the nodes {} ({} days)", o.dir, nodes,
            o.days);
  return 0;
}

int run_add_node(const SecurityOptions& o) {
  if (o.publish.empty() && o.subscribe.empty()) {
    throw std::invalid_argument("add-node " + o.node + ": neither --allow-publish nor --allow-subscribe: it would be granted nothing");
  }
  security::add_node(o.dir, security::NodeGrant{o.node, o.publish, o.subscribe}, validity_of(o));
  exec::say("tecs security add-node: keystore {}: node {} may publish {} topic(s) and subscribe to {} ({} days)", o.dir, o.node,
            o.publish.size(), o.subscribe.size(), o.days);
  return 0;
}

}  // namespace

CommandRunner add_security_command(CLI::App& app) {
  auto opt = std::make_shared<SecurityOptions>();
  auto* cmd = app.add_subcommand("security",
                                 "DDS Security keystores: tecs security init DIR; tecs security add-node NAME --keystore DIR ...\n"
                                 "(docs/dds.md, Security). Run with tecs launch SCENARIO --secure DIR.");
  cmd->require_subcommand(1);
  auto* init = cmd->add_subcommand("init",
                                   "Make a keystore: an identity CA and a permissions CA (EC P-256), the domain's governance\n"
                                   "(discovery, liveliness and data encrypted), and every TECS node's identity and permissions.\n"
                                   "Example: tecs security init keys/bench");
  init->add_option("dir", opt->dir, "Keystore folder (made if missing)")->required();
  add_validity_options(*init, *opt);
  auto* add = cmd->add_subcommand("add-node",
                                  "Add a node someone brings: its key, a certificate from the identity CA, and permissions\n"
                                  "for exactly these topics, signed by the permissions CA.\n"
                                  "Example: tecs security add-node lqr-controller --keystore keys/bench \\\n"
                                  "           --allow-publish tecs/ActuatorCommand tecs/NodeStatus \\\n"
                                  "           --allow-subscribe tecs/SensorFrame tecs/Guidance tecs/RunControl tecs/Scenario");
  add->add_option("name", opt->node, "The node's name (a-z, 0-9, - and _): --identity NAME when it runs")->required();
  add->add_option("--keystore", opt->dir, "Keystore folder (tecs security init)")->required()->check(CLI::ExistingDirectory);
  add->add_option("--allow-publish", opt->publish, "Topics it may publish (tecs/ActuatorCommand ...)");
  add->add_option("--allow-subscribe", opt->subscribe, "Topics it may subscribe to");
  add_validity_options(*add, *opt);
  return [opt, init] { return init->parsed() ? run_init(*opt) : run_add_node(*opt); };
}

}  // namespace tecs::apps
