#pragma once
// Signed documents as DDS Security wants them (OMG DDS Security 1.1, 9.4.1.2 and 9.4.1.3): the
// governance and permissions XML in an S/MIME (PKCS#7) message signed by the permissions CA,
// clear text with the signature detached, checked exactly as Cyclone's access-control plugin
// checks it (PKCS7_verify with the text flag, the permissions CA the only trusted certificate).

#include <filesystem>
#include <string>

#include "tecs/security/openssl.hpp"

namespace tecs::security {

//! The S/MIME message of text signed by the CA.
std::string smime_sign(const std::string& text, X509* ca_cert, EVP_PKEY* ca_key);
//! The signed text of file's S/MIME message (its content, message), if the CA signed it; else
//! throws SecurityError naming the file and the CA's file.
std::string smime_verified_text(const std::filesystem::path& file, const std::string& message, X509* ca_cert,
                                const std::filesystem::path& ca_file);

}  // namespace tecs::security
