#include "mapcomm/core/Quantizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mapcomm {

Quantizer::Quantizer(int valueBits) : bits_(valueBits), maxCode_(0) {
  if (valueBits < 1 || valueBits > 16)
    throw std::invalid_argument("bits.value must be in [1, 16], got " + std::to_string(valueBits));
  maxCode_ = (1u << valueBits) - 1u;
}

std::uint32_t Quantizer::encode(double value) const {
  const double clamped = std::min(1.0, std::max(0.0, value));
  return static_cast<std::uint32_t>(std::lround(clamped * maxCode_));
}

double Quantizer::decode(std::uint32_t code) const {
  return static_cast<double>(std::min(code, maxCode_)) / maxCode_;
}

double Quantizer::variance() const {
  const double step = 1.0 / maxCode_;
  return step * step / 12.0;
}

}  // namespace mapcomm
