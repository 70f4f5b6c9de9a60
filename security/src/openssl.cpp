#include "tecs/security/openssl.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <system_error>

namespace tecs::security {

namespace fs = std::filesystem;

std::string bio_text(BIO* b) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(b, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

BioPtr text_bio(const std::string& text) { return BioPtr(BIO_new_mem_buf(text.data(), static_cast<int>(text.size()))); }

std::string openssl_errors() {
  std::string all;
  while (const unsigned long e = ERR_get_error()) {
    char line[256];
    ERR_error_string_n(e, line, sizeof line);
    all += (all.empty() ? "" : "; ") + std::string(line);
  }
  return all.empty() ? "no detail" : all;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SecurityError("cannot read " + file.string() + ": " + std::generic_category().message(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& file, const std::string& text, bool private_file) {
  fs::create_directories(file.parent_path());
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw SecurityError("cannot write " + file.string() + ": " + std::generic_category().message(errno));
    out << text;
    if (!out) throw SecurityError("cannot write " + file.string() + ": " + std::generic_category().message(errno));
  }
  if (::chmod(file.c_str(), private_file ? 0600 : 0644) != 0) {
    throw SecurityError("cannot set the mode of " + file.string() + ": " + std::generic_category().message(errno));
  }
}

CertPtr read_certificate(const fs::path& file) {
  const std::string pem = read_file(file);
  BioPtr in = text_bio(pem);
  CertPtr cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!cert) throw SecurityError(file.string() + " is not a PEM certificate (" + openssl_errors() + ")");
  return cert;
}

KeyPtr read_private_key(const fs::path& file) {
  const std::string pem = read_file(file);
  BioPtr in = text_bio(pem);
  KeyPtr key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  if (!key) throw SecurityError(file.string() + " is not an unencrypted PEM private key (" + openssl_errors() + ")");
  return key;
}

std::string certificate_pem(X509* cert) {
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_X509(out.get(), cert) != 1) throw SecurityError("cannot write a certificate as PEM: " + openssl_errors());
  return bio_text(out.get());
}

std::string private_key_pem(EVP_PKEY* key) {
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    throw SecurityError("cannot write a private key as PEM: " + openssl_errors());
  }
  return bio_text(out.get());
}

std::string subject_name(X509* cert) {
  BioPtr out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return bio_text(out.get());
}

std::string time_text(const ASN1_TIME* t) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return "(an unreadable time)";
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

}  // namespace tecs::security
