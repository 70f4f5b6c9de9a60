#include "tecs/security/credentials.hpp"

#include <algorithm>
#include <ctime>
#include <map>

#include <openssl/x509_vfy.h>

#include "tecs/security/keystore_layout.hpp"
#include "tecs/security/openssl.hpp"
#include "tecs/security/permission_grants.hpp"
#include "tecs/security/smime.hpp"

namespace tecs::security {

namespace fs = std::filesystem;

namespace {

struct StoreCtxFree {
  void operator()(X509_STORE_CTX* c) const { X509_STORE_CTX_free(c); }
};

std::string whose(const std::string& node) { return "DDS Security identity " + node + ": "; }

// The certificate is signed by the CA and valid now (X509_verify_cert, as Cyclone's
// authentication plugin checks it).
void check_signed_by(X509* cert, const fs::path& cert_file, X509* ca, const fs::path& ca_file, const std::string& node) {
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int e = X509_STORE_CTX_get_error(ctx.get());
  X509* bad = X509_STORE_CTX_get_current_cert(ctx.get());
  const fs::path& bad_file = (bad && X509_cmp(bad, ca) == 0) ? ca_file : cert_file;
  if (e == X509_V_ERR_CERT_HAS_EXPIRED) {
    throw SecurityError(whose(node) + "certificate " + bad_file.string() + " expired on " +
                        time_text(X509_get0_notAfter(bad ? bad : cert)));
  }
  if (e == X509_V_ERR_CERT_NOT_YET_VALID) {
    throw SecurityError(whose(node) + "certificate " + bad_file.string() + " is not valid before " +
                        time_text(X509_get0_notBefore(bad ? bad : cert)));
  }
  throw SecurityError(whose(node) + "certificate " + cert_file.string() + " is not signed by the identity CA " + ca_file.string() + " (" +
                      X509_verify_cert_error_string(e) + ")");
}

// A subject name as its attributes ("CN=plant,O=TECS" -> {CN: plant, O: TECS}): DDS Security
// compares subjects attribute by attribute, in any order (Cyclone splits them at , / and |).
std::map<std::string, std::string> subject_attributes(const std::string& subject) {
  std::map<std::string, std::string> attributes;
  std::size_t from = 0;
  while (from <= subject.size()) {
    const std::size_t end = std::min(subject.find_first_of(",/|", from), subject.size());
    const std::string part = subject.substr(from, end - from);
    const std::size_t eq = part.find('=');
    if (!part.empty()) attributes[part.substr(0, eq)] = eq == std::string::npos ? "" : part.substr(eq + 1);
    from = end + 1;
  }
  return attributes;
}

// The signed permissions hold a grant for the certificate's subject that is valid now.
void check_grant(const std::string& permissions_text, const fs::path& file, const std::string& subject, const std::string& node) {
  const std::vector<GrantValidity> grants = grant_validities(permissions_text);
  const auto mine = std::find_if(grants.begin(), grants.end(),
                                 [&](const GrantValidity& g) { return subject_attributes(g.subject_name) == subject_attributes(subject); });
  if (mine == grants.end()) {
    throw SecurityError(whose(node) + "permissions " + file.string() + " hold no grant for the certificate's subject " + subject);
  }
  const std::string now = grant_time(static_cast<std::int64_t>(std::time(nullptr)));
  if (now < mine->not_before)
    throw SecurityError(whose(node) + "permissions " + file.string() + " are not valid before " + mine->not_before);
  if (now > mine->not_after) throw SecurityError(whose(node) + "permissions " + file.string() + " expired on " + mine->not_after);
}

}  // namespace

void check_node_name(const std::string& name) {
  const bool ok = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
  if (!ok) throw SecurityError("'" + name + "' is not a node name: 1-64 characters of a-z, 0-9, '-' and '_'");
}

std::vector<std::string> keystore_nodes(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "nodes", ec)) {
    if (e.is_directory()) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

dds::ParticipantSecurity node_credentials(const fs::path& dir, const std::string& node) {
  check_node_name(node);
  const KeystoreLayout k{fs::absolute(dir)};
  if (!fs::is_directory(k.dir)) throw SecurityError("no keystore at " + k.dir.string() + " (tecs security init " + dir.string() + ")");
  if (!fs::exists(k.identity_ca())) {
    const KeystoreLayout root{k.dir.parent_path()};  // given one of its folders (DIR/nodes)?
    throw SecurityError(k.dir.string() + " is not a keystore: it has no " + k.identity_ca().filename().string() +
                        (fs::exists(root.identity_ca()) ? "; the keystore is " + root.dir.string() + " (--secure " + root.dir.string() + ")"
                                                        : " (tecs security init DIR makes one)"));
  }
  if (!fs::is_directory(k.node_dir(node))) {
    std::string known;
    for (const std::string& n : keystore_nodes(k.dir)) known += (known.empty() ? "" : ", ") + n;
    throw SecurityError("the keystore " + k.dir.string() + " holds no identity " + node + " (it holds: " +
                        (known.empty() ? "none" : known) + "; tecs security add-node " + node + " --keystore " + dir.string() + ")");
  }
  try {
    const CertPtr identity_ca = read_certificate(k.identity_ca());
    const CertPtr cert = read_certificate(k.certificate(node));
    check_signed_by(cert.get(), k.certificate(node), identity_ca.get(), k.identity_ca(), node);
    const KeyPtr key = read_private_key(k.private_key(node));
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      throw SecurityError(whose(node) + "private key " + k.private_key(node).string() + " is not the key of certificate " +
                          k.certificate(node).string());
    }
    const CertPtr permissions_ca = read_certificate(k.permissions_ca());
    smime_verified_text(k.governance(), read_file(k.governance()), permissions_ca.get(), k.permissions_ca());
    const std::string permissions =
        smime_verified_text(k.permissions(node), read_file(k.permissions(node)), permissions_ca.get(), k.permissions_ca());
    check_grant(permissions, k.permissions(node), subject_name(cert.get()), node);
  } catch (const SecurityError& e) {
    const std::string what = e.what();
    if (what.rfind("DDS Security identity", 0) == 0) throw;
    throw SecurityError(whose(node) + what);
  }
  return dds::ParticipantSecurity{node,
                                  k.identity_ca().string(),
                                  k.certificate(node).string(),
                                  k.private_key(node).string(),
                                  k.permissions_ca().string(),
                                  k.governance().string(),
                                  k.permissions(node).string()};
}

}  // namespace tecs::security
