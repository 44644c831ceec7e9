#pragma once
// MSB-first bit packing of the abstraction payload.
#include <cstdint>
#include <vector>

namespace mapcomm {

class BitWriter {
 public:
  /// Appends the low `bits` bits of `value`, most significant first. Precondition: bits <= 32.
  void write(std::uint32_t value, int bits);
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
  long long remainingBits() const { return static_cast<long long>(bytes_.size()) * 8 - position_; }

 private:
  const std::vector<std::uint8_t>& bytes_;
  long long position_ = 0;
};

inline std::size_t bytesForBits(long long bits) { return static_cast<std::size_t>((bits + 7) / 8); }

}  // namespace mapcomm
