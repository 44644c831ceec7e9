// The path converter (the paper's equation 9) against the direct formula, and bit for bit
// against the value the previous whole-map distance transform gave: exp(-d2 / (2 sigma^2)) with
// d2 the integer squared distance to the nearest path cell, scaled as exp(-d2 * (1 / (2 sigma^2))).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "TestWorlds.hpp"
#include "mapcomm/core/PathWeights.hpp"

namespace mapcomm {
namespace {

// The previous implementation's value at `cell`: its table entry for the exact squared distance.
double previousValue(const GridShape& grid, const std::vector<int>& path, double sigma, int cell) {
  long long best = std::numeric_limits<long long>::max();
  const Cell p = grid.cellAt(cell);
  for (int j : path) {
    const Cell q = grid.cellAt(j);
    best = std::min(best, static_cast<long long>(p.row - q.row) * (p.row - q.row) + static_cast<long long>(p.col - q.col) * (p.col - q.col));
  }
  const double scale = 1.0 / (2.0 * sigma * sigma);
  return std::exp(-static_cast<double>(best) * scale);
}

TEST(PathWeightsTest, EqualsThePreviousValuesAndTheDirectFormulaOnRandomPaths) {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> size(1, 45);
    const GridShape grid{size(rng), size(rng)};
    std::uniform_int_distribution<int> cell(0, grid.cellCount() - 1), count(1, 14);
    std::vector<int> path;
    for (int i = count(rng); i > 0; --i) path.push_back(cell(rng));
    if (seed % 3 == 0) {  // a 4-connected walk, as the Actor's plans are
      path.assign(1, cell(rng));
      for (int i = 0; i < 60; ++i) {
        Cell c = grid.cellAt(path.back());
        (i % 2 ? c.row : c.col) += (rng() % 2) ? 1 : -1;
        if (grid.contains(c)) path.push_back(grid.index(c));
      }
    }
    std::uniform_real_distribution<double> sigma(0.5, 25.0);
    const double s = sigma(rng);
    PathConverter converter(grid, s);
    converter.setPath(path);
    const std::vector<double> direct = pathWeightsDirect(grid, path, s);
    for (int j = 0; j < grid.cellCount(); ++j) {
      ASSERT_EQ(converter.weight(j), previousValue(grid, path, s, j)) << "cell " << j;
      ASSERT_NEAR(converter.weight(j), direct[static_cast<std::size_t>(j)], 1e-12) << "cell " << j;
    }
    for (int j : path) EXPECT_EQ(converter.weight(j), 1.0);
  }
}

TEST(PathWeightsTest, OneConverterReusedAcrossPaths) {
  const GridShape grid{23, 31};
  PathConverter converter(grid, 6.5);
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> cell(0, grid.cellCount() - 1), count(1, 9);
  for (int trial = 0; trial < 8; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<int> path;
    for (int i = count(rng); i > 0; --i) path.push_back(cell(rng));
    converter.setPath(path);
    for (int j = 0; j < grid.cellCount(); ++j) ASSERT_EQ(converter.weight(j), previousValue(grid, path, 6.5, j));
  }
  converter.setPath({});
  for (int j = 0; j < grid.cellCount(); ++j) EXPECT_EQ(converter.weight(j), 0.0);
  EXPECT_THROW(PathConverter(grid, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace mapcomm
