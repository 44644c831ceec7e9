#include "mapcomm/io/Sha256.hpp"

#include <openssl/err.h>
#include <openssl/evp.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace mapcomm::io {

namespace {

std::string libcryptoError(const char* what) {
  const unsigned long code = ERR_get_error();
  char text[256] = "no detail";
  if (code != 0) ERR_error_string_n(code, text, sizeof text);
  return std::string("SHA-256 (OpenSSL libcrypto): ") + what + " (" + text + ")";
}

}  // namespace

Sha256::Sha256() : context_(EVP_MD_CTX_new()) {
  if (context_ == nullptr || EVP_DigestInit_ex(context_, EVP_sha256(), nullptr) != 1) {
    const std::string message = libcryptoError("cannot set up the digest");
    EVP_MD_CTX_free(context_);
    throw std::runtime_error(message);
  }
}

Sha256::~Sha256() { EVP_MD_CTX_free(context_); }

Sha256& Sha256::add(const void* data, std::size_t size) {
  if (finished_) throw std::logic_error("Sha256::add after finish()");
  if (size > 0 && EVP_DigestUpdate(context_, data, size) != 1)
    throw std::runtime_error(libcryptoError("cannot digest the data"));
  return *this;
}

Sha256::Digest Sha256::finish() {
  if (finished_) throw std::logic_error("Sha256::finish called twice");
  finished_ = true;
  Digest digest{};
  unsigned int size = 0;
  if (EVP_DigestFinal_ex(context_, digest.data(), &size) != 1 || size != digest.size())
    throw std::runtime_error(libcryptoError("cannot finish the digest"));
  return digest;
}

Sha256::Digest sha256(const std::string& bytes) {
  Sha256 hash;
  hash.add(bytes);
  return hash.finish();
}

Sha256::Digest sha256OfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("'" + path + "': cannot open the file to hash it");
  Sha256 hash;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    if (got > 0) hash.add(buffer.data(), static_cast<std::size_t>(got));
  }
  if (in.bad()) throw std::runtime_error("'" + path + "': read error while hashing");
  return hash.finish();
}

std::string toHex(const Sha256::Digest& digest) {
  static const char* digits = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * digest.size());
  for (std::uint8_t byte : digest) {
    hex += digits[byte >> 4];
    hex += digits[byte & 0xF];
  }
  return hex;
}

std::uint64_t leading64(const Sha256::Digest& digest) {
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value = value << 8 | digest[static_cast<std::size_t>(i)];
  return value;
}

}  // namespace mapcomm::io
