#pragma once
// OpenSSL objects owned by unique_ptr, and reading and writing PEM files, with errors that name
// the file and carry OpenSSL's own reason. The one place TECS calls libcrypto's object API.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

namespace tecs::security {

//! A keystore file that is missing, unreadable, malformed, expired or signed by the wrong CA.
class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
using CertPtr = std::unique_ptr<X509, X509Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, KeyFree>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Pkcs7Free>;
using BioPtr = std::unique_ptr<BIO, BioFree>;
using StorePtr = std::unique_ptr<X509_STORE, StoreFree>;

//! A read-only memory BIO over text (which must outlive it), and a memory BIO's contents.
BioPtr text_bio(const std::string& text);
std::string bio_text(BIO* b);

//! OpenSSL's queued errors as one line (and the queue cleared); "no detail" if there are none.
std::string openssl_errors();

//! The file's text; throws SecurityError naming it when it cannot be read.
std::string read_file(const std::filesystem::path& file);
//! Writes text to the file; mode 0600 when private (a key), else 0644.
void write_file(const std::filesystem::path& file, const std::string& text, bool private_file);

CertPtr read_certificate(const std::filesystem::path& file);
KeyPtr read_private_key(const std::filesystem::path& file);
std::string certificate_pem(X509* cert);
std::string private_key_pem(EVP_PKEY* key);

//! The certificate's subject as DDS Security compares it (RFC 2253: "CN=plant,O=TECS").
std::string subject_name(X509* cert);
//! A certificate time as "2026-12-21 14:30:00 UTC".
std::string time_text(const ASN1_TIME* t);

}  // namespace tecs::security
