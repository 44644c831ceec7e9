// BitWriter / BitReader against a literal reference: the bits written out as a string of '0' and
// '1', packed by hand into MSB-first bytes.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "TestWorlds.hpp"
#include "mapcomm/core/BitPacking.hpp"

namespace mapcomm {
namespace {

std::string binary(std::uint32_t value, int bits) {
  std::string text;
  for (int i = bits - 1; i >= 0; --i) text += ((value >> i) & 1u) ? '1' : '0';
  return text;
}

std::vector<std::uint8_t> packByHand(const std::string& bits) {
  std::vector<std::uint8_t> bytes((bits.size() + 7) / 8, 0);
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (bits[i] == '1') bytes[i / 8] = static_cast<std::uint8_t>(bytes[i / 8] | (0x80u >> (i % 8)));
  return bytes;
}

TEST(BitPacking, FieldsAreMsbFirstAndTheLastByteZeroPadded) {
  BitWriter writer;
  writer.write(0b101, 3);
  writer.write(0xff, 8);
  writer.write(0, 2);
  writer.write(1, 1);
  // 101 11111111 00 1 -> 10111111 11100100 (the last 2 bits padding)
  EXPECT_EQ(writer.bitCount(), 14);
  EXPECT_EQ(writer.bytes(), (std::vector<std::uint8_t>{0xbf, 0xe4}));
}

TEST(BitPacking, RandomFieldsMatchTheHandPackingAndReadBack) {
  const std::uint64_t seed = 20241216;
  SCOPED_TRACE(testing::seedMessage(seed));
  std::mt19937_64 rng(seed);
  for (int round = 0; round < 200; ++round) {
    std::vector<std::pair<std::uint32_t, int>> fields;
    BitWriter writer;
    std::string bits;
    const int count = static_cast<int>(rng() % 20);
    for (int i = 0; i < count; ++i) {
      const int width = static_cast<int>(rng() % 33);  // 0..32
      const std::uint32_t value = width == 0 ? 0u : static_cast<std::uint32_t>(rng()) >> (32 - width);
      fields.emplace_back(value, width);
      writer.write(value, width);
      bits += binary(value, width);
    }
    ASSERT_EQ(writer.bitCount(), static_cast<long long>(bits.size()));
    ASSERT_EQ(writer.bytes(), packByHand(bits)) << bits;
    ASSERT_EQ(writer.bytes().size(), bytesForBits(writer.bitCount()));
    BitReader reader(writer.bytes());
    for (const auto& [value, width] : fields) {
      std::uint32_t back = 0xdeadbeef;
      ASSERT_TRUE(reader.read(width, back));
      EXPECT_EQ(back, value);
    }
    EXPECT_TRUE(reader.atPadding());
  }
}

TEST(BitPacking, EliasGammaCodesAreTheTextbookOnes) {
  const std::vector<std::pair<std::uint32_t, std::string>> codes = {
      {1, "1"}, {2, "010"}, {3, "011"}, {4, "00100"}, {7, "00111"}, {8, "0001000"}, {17, "000010001"}};
  for (const auto& [value, code] : codes) {
    BitWriter writer;
    writer.writeGamma(value);
    EXPECT_EQ(writer.bytes(), packByHand(code)) << value;
    EXPECT_EQ(gammaBits(value), static_cast<int>(code.size())) << value;
    std::uint32_t back = 0;
    BitReader reader(writer.bytes());
    ASSERT_TRUE(reader.readGamma(back));
    EXPECT_EQ(back, value);
  }
  BitWriter largest;
  largest.writeGamma(0xffffffffu);
  EXPECT_EQ(largest.bitCount(), 63);
  std::uint32_t back = 0;
  BitReader reader(largest.bytes());
  ASSERT_TRUE(reader.readGamma(back));
  EXPECT_EQ(back, 0xffffffffu);
}

TEST(BitPacking, ReaderRefusesWhatIsNotThere) {
  const std::vector<std::uint8_t> one{0xb0};  // 1011 0000
  BitReader reader(one);
  std::uint32_t value = 7;
  EXPECT_FALSE(reader.read(9, value));
  EXPECT_EQ(value, 7u);  // unchanged
  ASSERT_TRUE(reader.read(3, value));
  EXPECT_EQ(value, 0b101u);
  EXPECT_EQ(reader.remainingBits(), 5);
  EXPECT_FALSE(reader.atPadding());  // a 1 is left
  ASSERT_TRUE(reader.read(1, value));
  EXPECT_TRUE(reader.atPadding());

  const std::vector<std::uint8_t> zeros(5, 0);  // 40 zeros: a gamma code longer than 32 bits
  BitReader gamma(zeros);
  EXPECT_FALSE(gamma.readGamma(value));
  const std::vector<std::uint8_t> cut{0x00, 0x01};  // 15 zeros, a 1, then nothing
  BitReader short_(cut);
  EXPECT_FALSE(short_.readGamma(value));
}

TEST(BitPacking, BitsForCount) {
  for (std::uint32_t count = 0; count < 70000; ++count) {
    int expected = 0;  // the smallest b with 2^b >= count
    while ((1ull << expected) < count) ++expected;
    ASSERT_EQ(bitsForCount(count), expected) << count;
  }
}

}  // namespace
}  // namespace mapcomm
