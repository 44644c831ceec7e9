#pragma once
// SHA-256 (FIPS 180-4), computed by OpenSSL's libcrypto (EVP interface): the project's one
// digest. It names a DEM file in a map's provenance (mapcomm-prepare-map) and, cut to its first
// 64 bits, is the scenario hash both robots compare in the handshake (ScenarioLoader).
// Speed: libcrypto uses the CPU's SHA extensions where it has them; on a 4096 x 4096 map (128 MiB
// of doubles) it took less time than the FNV-1a it replaced in each of 5 alternating runs
// (docs/results/core-bench.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

struct evp_md_ctx_st;  // OpenSSL's EVP_MD_CTX (openssl/evp.h stays out of this header)

namespace mapcomm::io {

class Sha256 {
 public:
  using Digest = std::array<std::uint8_t, 32>;

  /// Throws std::runtime_error if libcrypto cannot provide SHA-256 (e.g. a FIPS-only build
  /// without it).
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  /// Appends `size` bytes to the message. Precondition: finish() has not been called
  /// (std::logic_error otherwise).
  Sha256& add(const void* data, std::size_t size);
  Sha256& add(const std::string& bytes) { return add(bytes.data(), bytes.size()); }

  /// The digest of everything added. Once: afterwards add() and finish() throw std::logic_error.
  Digest finish();

 private:
  evp_md_ctx_st* context_ = nullptr;
  bool finished_ = false;
};

/// SHA-256 of a byte string.
Sha256::Digest sha256(const std::string& bytes);

/// SHA-256 of a file's bytes, read in blocks. Throws std::runtime_error naming the file if it
/// cannot be opened or read.
Sha256::Digest sha256OfFile(const std::string& path);

/// Lower-case hex, 64 characters (the usual printed form, e.g. sha256sum's).
std::string toHex(const Sha256::Digest& digest);

/// The first 8 bytes of the digest as a big-endian integer (so that its hex form is the first 16
/// characters of toHex): the 64-bit scenario hash of the handshake and the journals.
std::uint64_t leading64(const Sha256::Digest& digest);

}  // namespace mapcomm::io
