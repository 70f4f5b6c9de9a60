#include "tecs/security/smime.hpp"

#include <openssl/bio.h>
#include <openssl/pem.h>

namespace tecs::security {

namespace {

constexpr int kFlags = PKCS7_DETACHED | PKCS7_TEXT;

}  // namespace

std::string smime_sign(const std::string& text, X509* ca_cert, EVP_PKEY* ca_key) {
  BioPtr in = text_bio(text);
  Pkcs7Ptr p7(PKCS7_sign(ca_cert, ca_key, nullptr, in.get(), kFlags));
  if (!p7) throw SecurityError("cannot sign a document: " + openssl_errors());
  BioPtr again = text_bio(text);  // the clear text part of the message
  BioPtr out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), again.get(), kFlags) != 1) throw SecurityError("cannot write S/MIME: " + openssl_errors());
  return bio_text(out.get());
}

std::string smime_verified_text(const std::filesystem::path& file, const std::string& message, X509* ca_cert,
                                const std::filesystem::path& ca_file) {
  BioPtr in = text_bio(message);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &content));
  BioPtr content_owner(content);
  if (!p7 || !content) {
    throw SecurityError(file.string() + " is not a signed S/MIME document (" + openssl_errors() +
                        "); sign it with the permissions CA (tecs security init, add-node)");
  }
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca_cert);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    throw SecurityError(file.string() + " is not signed by the permissions CA " + ca_file.string() + " (" + openssl_errors() + ")");
  }
  return bio_text(out.get());
}

}  // namespace tecs::security
