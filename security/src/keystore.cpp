#include "tecs/security/keystore.hpp"

#include <algorithm>
#include <ctime>

#include <openssl/bn.h>
#include <openssl/ec.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include "tecs/dds/topics.hpp"
#include "tecs/security/credentials.hpp"
#include "tecs/security/keystore_layout.hpp"
#include "tecs/security/openssl.hpp"
#include "tecs/security/smime.hpp"

namespace tecs::security {

namespace fs = std::filesystem;

namespace {

struct BnFree {
  void operator()(BIGNUM* b) const { BN_free(b); }
};

// An EC P-256 key: one of the two key types Cyclone's authentication plugin takes.
KeyPtr new_key() {
  KeyPtr key(EVP_EC_gen("P-256"));
  if (!key) throw SecurityError("cannot make an EC P-256 key: " + openssl_errors());
  return key;
}

// The validity with its start fixed (0: an hour before now), read once, so that a node's
// certificate and permissions state the same times.
Validity fixed(const Validity& v) {
  return Validity{v.not_before_s != 0 ? v.not_before_s : static_cast<std::int64_t>(std::time(nullptr)) - 3600, v.days};
}
std::int64_t start_of(const Validity& v) { return v.not_before_s; }
std::int64_t end_of(const Validity& v) { return v.not_before_s + static_cast<std::int64_t>(v.days) * 86400; }

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || X509_add_ext(cert, ext, -1) != 1)
    throw SecurityError(std::string("cannot add a certificate extension ") + value + ": " + openssl_errors());
  X509_EXTENSION_free(ext);
}

// A certificate for `key` with subject CN=cn,O=TECS, signed by issuer (itself when null).
CertPtr issue(EVP_PKEY* key, const std::string& cn, X509* issuer, EVP_PKEY* issuer_key, bool ca, const Validity& v) {
  CertPtr cert(X509_new());
  X509_set_version(cert.get(), 2);
  std::unique_ptr<BIGNUM, BnFree> serial(BN_new());
  BN_rand(serial.get(), 127, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY);
  BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(cert.get()));
  ASN1_TIME_set(X509_getm_notBefore(cert.get()), static_cast<std::time_t>(start_of(v)));
  ASN1_TIME_set(X509_getm_notAfter(cert.get()), static_cast<std::time_t>(end_of(v)));
  X509_set_pubkey(cert.get(), key);
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509_NAME_add_entry_by_txt(name, "O", MBSTRING_ASC, reinterpret_cast<const unsigned char*>("TECS"), -1, -1, 0);
  X509* signer = issuer ? issuer : cert.get();
  X509_set_issuer_name(cert.get(), X509_get_subject_name(signer));
  add_extension(cert.get(), signer, NID_basic_constraints, ca ? "critical,CA:TRUE" : "critical,CA:FALSE");
  // A CA signs certificates, and (the permissions CA) S/MIME documents: digitalSignature too.
  add_extension(cert.get(), signer, NID_key_usage,
                ca ? "critical,digitalSignature,keyCertSign,cRLSign" : "critical,digitalSignature,keyAgreement");
  add_extension(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (X509_sign(cert.get(), issuer_key ? issuer_key : key, EVP_sha256()) == 0)
    throw SecurityError("cannot sign a certificate: " + openssl_errors());
  return cert;
}

void make_ca(const fs::path& cert_file, const fs::path& key_file, const std::string& cn, const Validity& v) {
  KeyPtr key = new_key();
  CertPtr cert = issue(key.get(), cn, nullptr, nullptr, true, v);
  write_file(key_file, private_key_pem(key.get()), true);
  write_file(cert_file, certificate_pem(cert.get()), false);
}

void check_topics(const std::vector<std::string>& topics, const std::string& node) {
  const auto& known = tecs_topics();
  for (const std::string& t : topics) {
    if (std::find(known.begin(), known.end(), t) != known.end()) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw SecurityError("node " + node + ": TECS has no topic " + t + " (topics: " + list + ")");
  }
}

}  // namespace

const std::vector<std::string>& tecs_topics() {
#define TECS_TOPIC_NAME(TYPE, NAME, PROFILE, CADENCE) NAME,
  static const std::vector<std::string> names = {TECS_TOPICS(TECS_TOPIC_NAME)};
#undef TECS_TOPIC_NAME
  return names;
}

const std::vector<NodeGrant>& tecs_node_grants() {
  static const std::vector<NodeGrant> grants = [] {
    const std::vector<std::string>& all = tecs_topics();
    const std::vector<std::string> plant_writes = {"tecs/SegmentTelemetry", "tecs/AccelSample",      "tecs/NavSample",
                                                   "tecs/SensorFrame",      "tecs/ControlAuthority", "tecs/RunControl",
                                                   "tecs/RateGroupHealth",  "tecs/NodeStatus",       "tecs/Scenario"};
    const std::vector<std::string> run_state = {"tecs/RunControl", "tecs/Scenario", "tecs/ControlAuthority"};
    auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
      a.insert(a.end(), b.begin(), b.end());
      return a;
    };
    return std::vector<NodeGrant>{
        // The plant records its own run (docs/recording.md): it reads every topic.
        {"plant", plant_writes, all},
        {"reel-controller",
         {"tecs/ActuatorCommand", "tecs/RateGroupHealth", "tecs/NodeStatus"},
         with({"tecs/SensorFrame", "tecs/Guidance", "tecs/NodeStatus"}, run_state)},
        {"crawler",
         {"tecs/Guidance", "tecs/RateGroupHealth", "tecs/NodeStatus"},
         with({"tecs/SensorFrame", "tecs/ManeuverRequest", "tecs/NodeStatus"}, run_state)},
        {"recorder", {}, all},
        {"bridge", {}, all},
        // Replay plays a plant's part, and the planner's for a reel controller under test (tecs
        // verify replays the recorded guidance into it); it reads what it replays (the type probe).
        {"replay", with(plant_writes, {"tecs/Guidance"}), all},
        {"operator", {"tecs/HandoverRequest", "tecs/ManeuverRequest"}, {"tecs/ControlAuthority", "tecs/RunControl", "tecs/NodeStatus"}},
    };
  }();
  return grants;
}

void init_keystore(const fs::path& dir, const Validity& asked) {
  const Validity v = fixed(asked);
  const KeystoreLayout k{dir};
  if (fs::exists(k.identity_ca()) || fs::exists(k.permissions_ca())) {
    throw SecurityError(dir.string() + " already holds a keystore (" + k.identity_ca().string() +
                        "); add nodes with tecs security add-node");
  }
  make_ca(k.identity_ca(), k.identity_ca_key(), "TECS Identity CA", v);
  make_ca(k.permissions_ca(), k.permissions_ca_key(), "TECS Permissions CA", v);
  const CertPtr pca = read_certificate(k.permissions_ca());
  const KeyPtr pca_key = read_private_key(k.permissions_ca_key());
  const std::string governance = governance_xml();
  write_file(k.governance_xml(), governance, false);
  write_file(k.governance(), smime_sign(governance, pca.get(), pca_key.get()), false);
  for (const NodeGrant& g : tecs_node_grants()) add_node(dir, g, v);
}

void add_node(const fs::path& dir, const NodeGrant& grant, const Validity& asked) {
  const Validity v = fixed(asked);
  check_node_name(grant.node);
  check_topics(grant.publish, grant.node);
  check_topics(grant.subscribe, grant.node);
  const KeystoreLayout k{dir};
  const CertPtr ica = read_certificate(k.identity_ca());
  const KeyPtr ica_key = read_private_key(k.identity_ca_key());
  const CertPtr pca = read_certificate(k.permissions_ca());
  const KeyPtr pca_key = read_private_key(k.permissions_ca_key());
  KeyPtr key = new_key();
  CertPtr cert = issue(key.get(), grant.node, ica.get(), ica_key.get(), false, v);
  write_file(k.private_key(grant.node), private_key_pem(key.get()), true);
  write_file(k.certificate(grant.node), certificate_pem(cert.get()), false);
  const std::string permissions = permissions_xml(grant, grant_time(start_of(v)), grant_time(end_of(v)));
  write_file(k.permissions_xml(grant.node), permissions, false);
  write_file(k.permissions(grant.node), smime_sign(permissions, pca.get(), pca_key.get()), false);
}

}  // namespace tecs::security
