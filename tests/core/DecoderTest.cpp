// The information-form decoder against the dense Kalman reference (the paper's equation 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "DenseKalman.hpp"
#include "TestWorlds.hpp"
#include "mapcomm/core/MapEstimator.hpp"

namespace mapcomm {
namespace {

struct Case {
  int rows, cols, directs, averages, maxAverageSize;
};

// Up to `size` random cells near a random centre (fewer where the edge clips), so averages
// overlap and chain like the Sensor's windows. Always at least one cell.
std::vector<int> randomCells(std::mt19937_64& rng, const GridShape& grid, int size) {
  std::uniform_int_distribution<int> row(0, grid.rows - 1), col(0, grid.cols - 1), offset(-4, 4);
  const Cell centre{row(rng), col(rng)};
  std::set<int> cells;
  for (int attempt = 0; attempt < 50 * size && static_cast<int>(cells.size()) < size; ++attempt) {
    const Cell c{centre.row + offset(rng), centre.col + offset(rng)};
    if (grid.contains(c)) cells.insert(grid.index(c));
  }
  if (cells.empty()) cells.insert(grid.index(centre));
  return {cells.begin(), cells.end()};
}

void checkAgainstDense(const Case& tc, std::uint64_t seed) {
  for (const auto factorisation : {MapEstimator::Factorisation::Sparse, MapEstimator::Factorisation::Envelope}) {
    SCOPED_TRACE(testing::seedMessage(seed) +
                 (factorisation == MapEstimator::Factorisation::Sparse ? " sparse LDL^T" : " envelope LDL^T"));
    std::mt19937_64 rng(seed);
    const GridShape grid{tc.rows, tc.cols};
    const double prior = 0.2;
    MapEstimator fast(grid, prior, factorisation);
    testing::DenseKalman dense(grid.cellCount(), prior);
    std::uniform_real_distribution<double> value(-0.2, 1.2), logVariance(-6.0, -1.0);
    std::uniform_int_distribution<int> size(2, tc.maxAverageSize), kind(0, tc.directs + tc.averages - 1);
    std::uniform_int_distribution<int> anyCell(0, grid.cellCount() - 1);
    int directs = tc.directs, averages = tc.averages;
    while (directs + averages > 0) {
      const double variance = std::pow(10.0, logVariance(rng));
      const bool direct = averages == 0 || (directs > 0 && kind(rng) < directs);
      if (direct) {
        const int cell = anyCell(rng);
        const double v = value(rng);
        fast.addDirect(cell, v, variance);
        dense.update({cell}, v, variance);
        --directs;
      } else {
        const std::vector<int> cells = randomCells(rng, grid, std::min(size(rng), grid.cellCount()));
        const double v = value(rng);
        fast.addAverage(cells, v, variance);
        dense.update(cells, v, variance);
        --averages;
      }
      if ((directs + averages) % 7 == 0) {  // interleave solves with updates, as the decoder does
        for (int j = 0; j < grid.cellCount(); ++j) ASSERT_NEAR(fast.mean(j), dense.mean()[j], 1e-9) << "cell " << j;
      }
    }
    for (int j = 0; j < grid.cellCount(); ++j) ASSERT_NEAR(fast.mean(j), dense.mean()[j], 1e-9) << "cell " << j;
    // Variances of touched cells, and a covariance block mixing touched and untouched cells.
    std::vector<int> touched;
    for (int j = 0; j < grid.cellCount(); ++j)
      if (fast.isTouched(j)) touched.push_back(j);
    std::shuffle(touched.begin(), touched.end(), rng);
    touched.resize(std::min<std::size_t>(touched.size(), 60));
    const int extra = anyCell(rng);  // possibly untouched
    if (std::find(touched.begin(), touched.end(), extra) == touched.end()) touched.push_back(extra);
    const Eigen::MatrixXd block = fast.covarianceBlock(touched);
    for (std::size_t a = 0; a < touched.size(); ++a)
      for (std::size_t b = 0; b < touched.size(); ++b)
        ASSERT_NEAR(block(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)), dense.covariance()(touched[a], touched[b]), 1e-9);
    // Sigma * delta on a few cells.
    const Eigen::MatrixXd delta = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(touched.size()), 3);
    const MapEstimator::SparseRows product = fast.covarianceTimes(touched, delta);
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(grid.cellCount(), 3);
    for (std::size_t a = 0; a < touched.size(); ++a) full.row(touched[a]) += delta.row(static_cast<Eigen::Index>(a));
    const Eigen::MatrixXd expected = dense.covariance() * full;
    Eigen::MatrixXd got = Eigen::MatrixXd::Zero(grid.cellCount(), 3);
    for (std::size_t i = 0; i < product.cells.size(); ++i) got.row(product.cells[i]) += product.values.row(static_cast<Eigen::Index>(i));
    for (int j = 0; j < grid.cellCount(); ++j)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(got(j, c), expected(j, c), 1e-9) << "cell " << j;
  }
}

TEST(DecoderTest, MatchesDenseKalmanOnSmallMaps) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) checkAgainstDense(Case{8, 8, 40, 25, 12}, seed);
}

TEST(DecoderTest, MatchesDenseKalmanOnMediumMaps) {
  for (std::uint64_t seed = 100; seed < 106; ++seed) checkAgainstDense(Case{24, 24, 200, 80, 40}, seed);
}

TEST(DecoderTest, MatchesDenseKalmanOn64x64) {
  checkAgainstDense(Case{64, 64, 150, 60, 60}, 4242);
}

// The sparse factorisation reuses its ordering and symbolic analysis while no average arrives
// (direct readings only change M's values). That must give what a fresh analysis gives, bit for
// bit: the published results depend on it. One estimator solves after every reading (reusing
// the analysis after each direct one), a copy of its readings is solved only at the end.
TEST(DecoderTest, SparseFactorisationReusedForDirectReadingsEqualsAFreshOneBitForBit) {
  const GridShape grid{20, 20};
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  std::uniform_int_distribution<int> anyCell(0, grid.cellCount() - 1);
  MapEstimator stepwise(grid, 0.2), once(grid, 0.2);
  for (int round = 0; round < 12; ++round) {
    const std::vector<int> cells = randomCells(rng, grid, 9);
    const double v = value(rng);
    stepwise.addAverage(cells, v, 1e-4);
    once.addAverage(cells, v, 1e-4);
    stepwise.update();
    for (int k = 0; k < 5; ++k) {  // direct readings on cells of the averages: M's values change
      const int cell = cells[static_cast<std::size_t>(k) % cells.size()];
      const double d = value(rng);
      stepwise.addDirect(cell, d, 1e-3);
      once.addDirect(cell, d, 1e-3);
      stepwise.update();
    }
    const int other = anyCell(rng);
    stepwise.addDirect(other, 0.5, 1e-3);
    once.addDirect(other, 0.5, 1e-3);
  }
  for (int j = 0; j < grid.cellCount(); ++j) ASSERT_EQ(stepwise.mean(j), once.mean(j)) << "cell " << j;
  const std::vector<int> block = {0, 21, 42, 210, 399};
  EXPECT_EQ(stepwise.covarianceBlock(block), once.covarianceBlock(block));
}

TEST(DecoderTest, UntouchedCellsKeepThePrior) {
  MapEstimator fast(GridShape{16, 16}, 0.3);
  fast.addAverage({0, 1, 2, 17}, 0.9, 1e-3);
  fast.addDirect(5, 0.1, 1e-3);
  EXPECT_DOUBLE_EQ(fast.mean(200), 0.3);
  EXPECT_NE(fast.mean(0), 0.3);
  EXPECT_EQ(fast.touchedCellCount(), 5);
  EXPECT_DOUBLE_EQ(fast.covarianceBlock({200})(0, 0), 1.0);
}

TEST(DecoderTest, ProjectionClampsOutputButNotTheCarriedMean) {
  MapEstimator fast(GridShape{4, 4}, 0.5);
  fast.addDirect(3, 1.4, 1e-6);
  EXPECT_GT(fast.mean(3), 1.0);
  EXPECT_DOUBLE_EQ(fast.projectedMean()[3], 1.0);
  fast.update();
  EXPECT_DOUBLE_EQ(fast.projectedMeanAt(3), 1.0);
}

TEST(DecoderTest, UpdateReportsExactlyTheCellsWhoseProjectedMeanChanged) {
  const GridShape grid{12, 12};
  MapEstimator fast(grid, 0.2);
  std::vector<double> before(static_cast<std::size_t>(grid.cellCount()), 0.2);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> value(-0.3, 1.3);
  for (int round = 0; round < 12; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    if (round % 3 != 2) {  // every third round: no readings, nothing may change
      fast.addAverage(randomCells(rng, grid, 6), value(rng), 1e-3);
      fast.addDirect(static_cast<int>(rng() % 144), value(rng), 1e-2);
    }
    const std::vector<int> changed = fast.update();
    std::set<int> expected;
    for (int j = 0; j < grid.cellCount(); ++j) {
      const double now = fast.projectedMeanAt(j);
      EXPECT_GE(now, 0.0);
      EXPECT_LE(now, 1.0);
      EXPECT_EQ(now, std::min(1.0, std::max(0.0, fast.mean(j))));
      if (now != before[static_cast<std::size_t>(j)]) expected.insert(j);
      before[static_cast<std::size_t>(j)] = now;
    }
    EXPECT_EQ(std::set<int>(changed.begin(), changed.end()), expected);
    EXPECT_EQ(std::set<int>(changed.begin(), changed.end()).size(), changed.size());  // each once
    if (round % 3 == 2) {
      EXPECT_TRUE(changed.empty());
    }
  }
}

TEST(DecoderTest, RejectsNonPositiveVariance) {
  MapEstimator fast(GridShape{4, 4}, 0.5);
  EXPECT_THROW(fast.addDirect(1, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(fast.addAverage({1, 2}, 0.5, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mapcomm
