// percentiles(): nearest rank, against its definition evaluated by brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "TestWorlds.hpp"
#include "mapcomm/core/RunSummary.hpp"

namespace mapcomm {
namespace {

// The nearest-rank q-percentile: the smallest sample such that at least q * n samples are <= it.
double bruteForce(const std::vector<double>& samples, double q) {
  double best = 0.0;
  bool found = false;
  for (double candidate : samples) {
    const auto atMost = std::count_if(samples.begin(), samples.end(), [&](double s) { return s <= candidate; });
    if (static_cast<double>(atMost) >= q * static_cast<double>(samples.size()) && (!found || candidate < best)) {
      best = candidate;
      found = true;
    }
  }
  return best;
}

TEST(Percentiles, LiteralCases) {
  EXPECT_EQ(percentiles({}).p50, 0.0);
  EXPECT_EQ(percentiles({}).p99, 0.0);
  EXPECT_EQ(percentiles({4.5}).p50, 4.5);
  EXPECT_EQ(percentiles({4.5}).p99, 4.5);
  std::vector<double> hundred;
  for (int i = 100; i >= 1; --i) hundred.push_back(i);  // unsorted on purpose
  EXPECT_EQ(percentiles(hundred).p50, 50.0);
  EXPECT_EQ(percentiles(hundred).p99, 99.0);
  EXPECT_EQ(percentiles({3, 1, 2, 10, 9, 8, 7, 6, 5, 4}).p50, 5.0);
  EXPECT_EQ(percentiles({3, 1, 2, 10, 9, 8, 7, 6, 5, 4}).p99, 10.0);
}

TEST(Percentiles, MatchTheDefinitionOnRandomSamples) {
  const std::uint64_t seed = 5;
  SCOPED_TRACE(testing::seedMessage(seed));
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> times(2.0);
  for (int round = 0; round < 300; ++round) {
    std::vector<double> samples(1 + rng() % 400);
    for (double& s : samples) s = round % 3 == 0 ? static_cast<double>(rng() % 7) : times(rng);  // with ties
    const Percentiles p = percentiles(samples);
    ASSERT_EQ(p.p50, bruteForce(samples, 0.50)) << samples.size() << " samples";
    ASSERT_EQ(p.p99, bruteForce(samples, 0.99)) << samples.size() << " samples";
  }
}

}  // namespace
}  // namespace mapcomm
