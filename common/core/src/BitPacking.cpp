#include "mapcomm/core/BitPacking.hpp"

namespace mapcomm {

void BitWriter::write(std::uint32_t value, int bits) {
  for (int b = bits - 1; b >= 0; --b) {
    if (bitCount_ % 8 == 0) bytes_.push_back(0);
    if ((value >> b) & 1u) bytes_.back() |= static_cast<std::uint8_t>(0x80u >> (bitCount_ % 8));
    ++bitCount_;
  }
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

}  // namespace mapcomm
