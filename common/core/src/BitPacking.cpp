#include "mapcomm/core/BitPacking.hpp"

namespace mapcomm {

void BitWriter::write(std::uint32_t value, int bits) {
  for (int b = bits - 1; b >= 0; --b) {
    if (bitCount_ % 8 == 0) bytes_.push_back(0);
    if ((value >> b) & 1u) bytes_.back() |= static_cast<std::uint8_t>(0x80u >> (bitCount_ % 8));
    ++bitCount_;
  }
}

void BitWriter::writeGamma(std::uint32_t value) {
  const int width = gammaBits(value) / 2 + 1;  // significant bits of value
  write(0, width - 1);
  write(value, width);
}

bool BitReader::read(int bits, std::uint32_t& value) {
  if (remainingBits() < bits) return false;
  std::uint32_t out = 0;
  for (int b = 0; b < bits; ++b) {
    const std::uint8_t byte = bytes_[static_cast<std::size_t>(position_ / 8)];
    out = (out << 1) | ((byte >> (7 - position_ % 8)) & 1u);
    ++position_;
  }
  value = out;
  return true;
}

bool BitReader::readGamma(std::uint32_t& value) {
  int zeros = 0;
  std::uint32_t bit = 0;
  for (;;) {
    if (!read(1, bit)) return false;
    if (bit) break;
    if (++zeros > 31) return false;
  }
  std::uint32_t rest = 0;
  if (!read(zeros, rest)) return false;
  value = (1u << zeros) | rest;
  return true;
}

bool BitReader::atPadding() const {
  const long long left = remainingBits();
  if (left < 0 || left >= 8) return false;
  if (left == 0) return true;
  const std::uint8_t last = bytes_.back();
  return (last & ((1u << left) - 1u)) == 0;
}

int gammaBits(std::uint32_t value) {
  int width = 0;
  while (width < 32 && (value >> width) > 1u) ++width;  // floor(log2 value)
  return 2 * width + 1;
}

int bitsForCount(std::uint32_t count) {
  int bits = 0;
  while (bits < 32 && (std::uint64_t{1} << bits) < count) ++bits;
  return bits;
}

}  // namespace mapcomm
