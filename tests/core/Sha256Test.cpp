// io::Sha256 (libcrypto's SHA-256) against the NIST test vectors of FIPS 180-4 (the "SHA-256"
// examples of NIST's Cryptographic Standards and Guidelines, and the one-million-'a' message of
// the NIST SHAVS), whole and split into pieces at every offset, and the 64-bit scenario hash
// taken from it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "mapcomm/io/Sha256.hpp"

namespace mapcomm::io {
namespace {

struct Vector {
  std::string message;
  const char* digest;
};

const Vector kNist[] = {
    {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
    {"abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
    {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
     "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
    {"abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu",
     "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"},
    {std::string(1000000, 'a'), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"},
};

TEST(Sha256, NistVectors) {
  for (const Vector& v : kNist) EXPECT_EQ(toHex(sha256(v.message)), v.digest) << "message of " << v.message.size() << " bytes";
}

TEST(Sha256, PiecesGiveTheDigestOfTheWhole) {
  // Every split of the short messages into two pieces (across the 64-byte block boundary of the
  // 112-byte one), and the million 'a' in pieces of 997 bytes.
  for (const Vector& v : kNist) {
    if (v.message.size() > 200) continue;
    for (std::size_t cut = 0; cut <= v.message.size(); ++cut) {
      Sha256 hash;
      hash.add(v.message.data(), cut).add(v.message.data() + cut, v.message.size() - cut);
      EXPECT_EQ(toHex(hash.finish()), v.digest) << "cut at " << cut << " of " << v.message.size();
    }
  }
  const std::string million(1000000, 'a');
  Sha256 hash;
  for (std::size_t at = 0; at < million.size(); at += 997) hash.add(million.data() + at, std::min<std::size_t>(997, million.size() - at));
  EXPECT_EQ(toHex(hash.finish()), kNist[4].digest);
}

TEST(Sha256, OfAFile) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("mapcomm-sha256-" + std::to_string(::getpid()));
  std::ofstream(file, std::ios::binary) << kNist[4].message;
  EXPECT_EQ(toHex(sha256OfFile(file.string())), kNist[4].digest);  // several read blocks
  std::filesystem::remove(file);
  EXPECT_THROW(sha256OfFile(file.string()), std::runtime_error);
}

TEST(Sha256, Leading64IsTheFirstSixteenHexDigits) {
  EXPECT_EQ(leading64(sha256("abc")), 0xba7816bf8f01cfeaULL);
  EXPECT_EQ(leading64(sha256("")), 0xe3b0c44298fc1c14ULL);
}

TEST(Sha256, UsedOnce) {
  Sha256 hash;
  hash.add("abc");
  EXPECT_EQ(toHex(hash.finish()), kNist[1].digest);
  EXPECT_THROW(hash.add("x"), std::logic_error);
  EXPECT_THROW(hash.finish(), std::logic_error);
}

}  // namespace
}  // namespace mapcomm::io
