// The Quantizer: its levels, clamping and the step^2 / 12 variance the decoder adds to V^S,
// checked against the empirical variance of the rounding error of uniform values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "TestWorlds.hpp"
#include "mapcomm/core/Quantizer.hpp"

namespace mapcomm {
namespace {

TEST(Quantizer, LevelsIncludeZeroAndOne) {
  for (int bits : {1, 2, 4, 8, 12, 16}) {
    const Quantizer q(bits);
    const std::uint32_t top = (1u << bits) - 1u;
    EXPECT_EQ(q.maxCode(), top);
    EXPECT_EQ(q.encode(0.0), 0u);
    EXPECT_EQ(q.encode(1.0), top);
    EXPECT_EQ(q.decode(0), 0.0);
    EXPECT_EQ(q.decode(top), 1.0);
    EXPECT_EQ(q.encode(-0.3), 0u) << "clamped";
    EXPECT_EQ(q.encode(1.7), top) << "clamped";
    EXPECT_EQ(q.decode(top + 5), 1.0) << "codes beyond the top decode as the top";
    for (std::uint32_t code = 0; code <= std::min<std::uint32_t>(top, 300); ++code)
      EXPECT_EQ(q.encode(q.decode(code)), code) << bits << " bits, code " << code;
  }
}

TEST(Quantizer, RoundsToTheNearestLevel) {
  const Quantizer q(4);  // step 1/15
  const double step = 1.0 / 15.0;
  EXPECT_EQ(q.encode(0.49 * step), 0u);
  EXPECT_EQ(q.encode(0.51 * step), 1u);
  EXPECT_EQ(q.encode(7.4 * step), 7u);
  EXPECT_EQ(q.encode(7.6 * step), 8u);
}

TEST(Quantizer, VarianceIsTheEmpiricalRoundingErrorVariance) {
  const std::uint64_t seed = 77;
  SCOPED_TRACE(testing::seedMessage(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int bits : {2, 4, 6, 8}) {
    const Quantizer q(bits);
    const double step = 1.0 / ((1u << bits) - 1u);
    EXPECT_DOUBLE_EQ(q.variance(), step * step / 12.0);
    const int n = 400000;
    double sum = 0.0, sumSquares = 0.0;
    for (int i = 0; i < n; ++i) {
      const double value = uniform(rng);
      const double error = q.decode(q.encode(value)) - value;
      ASSERT_LE(std::abs(error), step / 2 + 1e-12);
      sum += error;
      sumSquares += error * error;
    }
    const double mean = sum / n;
    const double variance = sumSquares / n - mean * mean;
    // The sample variance of n uniform errors has a relative standard deviation of about
    // sqrt(0.8 / n) = 0.14 %; 2 % is far outside it.
    EXPECT_NEAR(variance / q.variance(), 1.0, 0.02) << bits << " bits";
  }
}

TEST(Quantizer, RefusesBitsOutsideOneToSixteen) {
  EXPECT_THROW(Quantizer(0), std::invalid_argument);
  EXPECT_THROW(Quantizer(17), std::invalid_argument);
}

}  // namespace
}  // namespace mapcomm
