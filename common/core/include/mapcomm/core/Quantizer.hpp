#pragma once
// Uniform quantisation of transmitted values on [0, 1] with n_m bits.
#include <cstdint>

namespace mapcomm {

class Quantizer {
 public:
  /// Precondition: 1 <= valueBits <= 16.
  explicit Quantizer(int valueBits);
  int bits() const { return bits_; }
  std::uint32_t maxCode() const { return maxCode_; }
  /// Clamps to [0, 1], then rounds to the nearest of 2^bits levels (0 and 1 included).
  std::uint32_t encode(double value) const;
  double decode(std::uint32_t code) const;
  /// Variance of the rounding error, step^2 / 12 with step = 1 / (2^bits - 1); the decoder adds
  /// it to the channel noise variance V^S.
  double variance() const;

 private:
  int bits_;
  std::uint32_t maxCode_;
};

}  // namespace mapcomm
