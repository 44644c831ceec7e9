#pragma once
// MSB-first bit packing of the wire payloads (abstraction payload, plan body), with Elias-gamma
// codes for small positive integers (docs/protocol.md).
#include <cstdint>
#include <vector>

namespace mapcomm {

class BitWriter {
 public:
  /// Appends the low `bits` bits of `value`, most significant first. Precondition: bits <= 32.
  void write(std::uint32_t value, int bits);
  /// Appends the Elias-gamma code of `value` (floor(log2 v) zeros, then v in binary):
  /// 2 floor(log2 v) + 1 bits. Precondition: value >= 1.
  void writeGamma(std::uint32_t value);
  /// The packed bytes, the last one zero-padded.
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  long long bitCount() const { return bitCount_; }

 private:
  std::vector<std::uint8_t> bytes_;
  long long bitCount_ = 0;
};

class BitReader {
 public:
  explicit BitReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
  /// Reads `bits` bits; returns false (and leaves `value` unchanged) if too few remain.
  bool read(int bits, std::uint32_t& value);
  /// Reads an Elias-gamma code; false if the bits run out or the code exceeds 32 bits.
  bool readGamma(std::uint32_t& value);
  long long remainingBits() const { return static_cast<long long>(bytes_.size()) * 8 - position_; }
  /// True if fewer than 8 bits remain and all of them are 0 (the zero padding of the last byte).
  bool atPadding() const;

 private:
  const std::vector<std::uint8_t>& bytes_;
  long long position_ = 0;
};

inline std::size_t bytesForBits(long long bits) { return static_cast<std::size_t>((bits + 7) / 8); }
/// Bits of the Elias-gamma code of `value` >= 1.
int gammaBits(std::uint32_t value);
/// Bits needed to write any value in 0 .. count-1 (0 for count <= 1).
int bitsForCount(std::uint32_t count);

}  // namespace mapcomm
