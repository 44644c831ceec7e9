// The predecessor's QP decoder (paper's equation 3, common/qp) against independent references:
//  (a) the dense equality-constrained least-norm solution when the bounds are inactive,
//  (b) KKT conditions and random feasible points when the bounds are active,
//  (c) duplicate and dependent rows from the real 15 x 15 codebook,
//  (d) a noise-free in-process run against the Kalman decoder.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <set>

#include "TestWorlds.hpp"
#include "TinyScenario.hpp"
#include "mapcomm/core/Abstraction.hpp"
#include "mapcomm/core/Codebook.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/core/Quantizer.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/qp/QpDecoder.hpp"

namespace mapcomm {
namespace {

using Eq = QpDecoderOptions::Equality;

QpDecoderOptions withEquality(Eq equality) {
  QpDecoderOptions o;
  o.equality = equality;
  return o;
}

// A random linear system on a small grid: distinct rows (direct readings and averages of
// random cell sets near a random centre), o = A * truth (noise-free).
struct System {
  GridShape grid;
  std::vector<std::vector<int>> rows;
  Eigen::MatrixXd a;
  Eigen::VectorXd truth, o;
};

System randomSystem(std::mt19937_64& rng, GridShape grid, int rowCount, double truthLo, double truthHi) {
  System s;
  s.grid = grid;
  const int n = grid.cellCount();
  std::uniform_real_distribution<double> value(truthLo, truthHi);
  s.truth.resize(n);
  for (int j = 0; j < n; ++j) s.truth(j) = value(rng);
  std::uniform_int_distribution<int> cell(0, n - 1), size(1, 8), offset(-2, 2);
  std::set<std::vector<int>> seen;
  while (static_cast<int>(s.rows.size()) < rowCount) {
    const Cell centre = grid.cellAt(cell(rng));
    const int want = size(rng);
    std::set<int> cells;
    for (int attempt = 0; attempt < 40 && static_cast<int>(cells.size()) < want; ++attempt) {
      const Cell c{centre.row + offset(rng), centre.col + offset(rng)};
      if (grid.contains(c)) cells.insert(grid.index(c));
    }
    if (cells.empty()) continue;
    std::vector<int> row(cells.begin(), cells.end());
    if (seen.insert(row).second) s.rows.push_back(row);
  }
  s.a = Eigen::MatrixXd::Zero(rowCount, n);
  for (int i = 0; i < rowCount; ++i)
    for (int j : s.rows[static_cast<std::size_t>(i)]) s.a(i, j) = 1.0 / static_cast<double>(s.rows[static_cast<std::size_t>(i)].size());
  s.o = s.a * s.truth;
  return s;
}

void feed(MapDecoder& decoder, const System& s) {
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    if (s.rows[i].size() == 1)
      decoder.addDirect(s.rows[i][0], s.o(static_cast<Eigen::Index>(i)), 1e-9);
    else
      decoder.addAverage(s.rows[i], s.o(static_cast<Eigen::Index>(i)), 1e-9);
  }
}

Eigen::VectorXd toVector(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }

// x = x0 + A^T (A A^T)^-1 (o - A x0): the minimiser of ||x - x0|| on A x = o (A full row rank).
Eigen::VectorXd leastNorm(const Eigen::MatrixXd& a, const Eigen::VectorXd& o, const Eigen::VectorXd& x0) {
  const Eigen::MatrixXd gram = a * a.transpose();
  return x0 + a.transpose() * gram.ldlt().solve(o - a * x0);
}

// ----------------------------------------------------------------------------------------------
// (a) Bounds inactive: the QP must equal the dense least-norm solution.
TEST(QpDecoderTest, MatchesDenseLeastNormSolutionWhenBoundsAreInactive) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    std::mt19937_64 rng(seed);
    const GridShape grid{6, 7};
    const int m = 4 + static_cast<int>(seed % 5) * 5;  // 4 .. 24 rows, fewer than the 42 cells
    const System s = randomSystem(rng, grid, m, 0.3, 0.7);
    if (Eigen::FullPivLU<Eigen::MatrixXd>(s.a).rank() < m) continue;  // needs A A^T invertible
    const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(grid.cellCount(), 0.5);
    const Eigen::VectorXd ref = leastNorm(s.a, s.o, x0);
    if (ref.minCoeff() < 0.0 || ref.maxCoeff() > 1.0) continue;  // bounds would be active
    for (Eq eq : {Eq::Elastic, Eq::Exact}) {
      QpDecoder qp(grid, 0.5, withEquality(eq));
      feed(qp, s);
      const Eigen::VectorXd x = toVector(qp.projectedMean());
      EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 1e-6)
          << testing::seedMessage(seed) << (eq == Eq::Exact ? " exact" : " elastic") << " status " << qp.lastSolve().statusName;
      EXPECT_EQ(qp.rowCount(), m);
    }
    ++checked;
  }
  EXPECT_GE(checked, 12) << "too few random systems had inactive bounds";
}

// (b) Bounds active, an exact small case: mean(x0, x1) = 0.98, mean(x1, x2) = 0.5, prior 0.5.
// Without bounds the least-norm point has x0 = 1.14; with x0 <= 1 active the optimum is
// x = (1, 0.96, 0.04) (fix x0 = 1; the rest is the least-norm split of d1 = -d2 = 0.46).
TEST(QpDecoderTest, ActiveUpperBoundSmallCase) {
  Eigen::MatrixXd a(2, 3);
  a << 0.5, 0.5, 0.0, 0.0, 0.5, 0.5;
  const Eigen::VectorXd unbounded = leastNorm(a, Eigen::Vector2d(0.98, 0.5), Eigen::Vector3d::Constant(0.5));
  ASSERT_NEAR(unbounded(0), 1.14, 1e-12);
  for (Eq eq : {Eq::Elastic, Eq::Exact}) {
    QpDecoder qp(GridShape{1, 3}, 0.5, withEquality(eq));
    qp.addAverage({0, 1}, 0.98, 1e-9);
    qp.addAverage({2, 1}, 0.5, 1e-9);
    const std::vector<double> x = qp.projectedMean();
    EXPECT_NEAR(x[0], 1.0, 1e-6);
    EXPECT_NEAR(x[1], 0.96, 1e-6);
    EXPECT_NEAR(x[2], 0.04, 1e-6);
  }
}

// (b) Bounds active on random systems: feasibility, bounds, the KKT sign conditions, and no
// random feasible point is closer to x0.
TEST(QpDecoderTest, ActiveBoundsSatisfyKktAndBeatFeasiblePoints) {
  int checked = 0;
  for (std::uint64_t seed = 100; seed < 130; ++seed) {
    std::mt19937_64 rng(seed);
    const GridShape grid{5, 6};
    const int m = 6 + static_cast<int>(seed % 4) * 3;
    const System s = randomSystem(rng, grid, m, 0.05, 0.35);  // truth strictly inside [0, 1]
    if (Eigen::FullPivLU<Eigen::MatrixXd>(s.a).rank() < m) continue;
    const double prior = 0.9;  // far above the truth: the least-norm point tends to undershoot 0
    const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(grid.cellCount(), prior);
    const Eigen::VectorXd unbounded = leastNorm(s.a, s.o, x0);
    if (unbounded.minCoeff() >= 0.0 && unbounded.maxCoeff() <= 1.0) continue;  // want active bounds
    ++checked;
    QpDecoder qp(grid, prior);
    feed(qp, s);
    const Eigen::VectorXd x = toVector(qp.projectedMean());
    SCOPED_TRACE(testing::seedMessage(seed));
    // Feasibility and bounds.
    EXPECT_LT((s.a * x - s.o).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_GE(x.minCoeff(), 0.0);
    EXPECT_LE(x.maxCoeff(), 1.0);
    // KKT: (x - x0) + A^T mu = z, z_j >= 0 where x_j = 0, z_j <= 0 where x_j = 1, z_j = 0 elsewhere.
    std::vector<int> free, lower, upper;
    for (int j = 0; j < grid.cellCount(); ++j) {
      if (x(j) < 1e-6) lower.push_back(j);
      else if (x(j) > 1.0 - 1e-6) upper.push_back(j);
      else free.push_back(j);
    }
    EXPECT_FALSE(lower.empty() && upper.empty()) << "the QP's solution has no active bound";
    const Eigen::VectorXd g = x - x0;
    Eigen::MatrixXd aFree(m, static_cast<Eigen::Index>(free.size()));
    Eigen::VectorXd gFree(static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) {
      aFree.col(static_cast<Eigen::Index>(k)) = s.a.col(free[k]);
      gFree(static_cast<Eigen::Index>(k)) = g(free[k]);
    }
    const Eigen::VectorXd mu = aFree.transpose().completeOrthogonalDecomposition().solve(-gFree);
    EXPECT_LT((aFree.transpose() * mu + gFree).cwiseAbs().maxCoeff(), 1e-5) << "stationarity on the free cells";
    const Eigen::VectorXd z = g + s.a.transpose() * mu;
    for (int j : lower) EXPECT_GE(z(j), -1e-5) << "lower-bound multiplier of cell " << j;
    for (int j : upper) EXPECT_LE(z(j), 1e-5) << "upper-bound multiplier of cell " << j;
    // Random feasible points: the truth plus small moves in the null space of A.
    const double best = (x - x0).norm();
    EXPECT_LE(best, (s.truth - x0).norm() + 1e-7);
    const Eigen::MatrixXd null = Eigen::FullPivLU<Eigen::MatrixXd>(s.a).kernel();
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd zvec(null.cols());
      for (Eigen::Index k = 0; k < zvec.size(); ++k) zvec(k) = normal(rng);
      Eigen::VectorXd step = null * zvec;
      step *= 0.04 / step.cwiseAbs().maxCoeff();  // stays inside [0.01, 0.39]
      const Eigen::VectorXd y = s.truth + step;
      ASSERT_LT((s.a * y - s.o).cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_LE(best, (y - x0).norm() + 1e-7);
    }
  }
  EXPECT_GE(checked, 8) << "too few random systems had active bounds";
}

// ----------------------------------------------------------------------------------------------
TEST(QpDecoderTest, IdenticalRowsAreDeduplicatedAndConflictingRowsAveraged) {
  QpDecoder qp(GridShape{4, 4}, 0.2);
  qp.addDirect(5, 0.7, 1e-9);
  qp.addDirect(5, 0.7, 1e-9, 3);
  qp.addAverage({5}, 0.7, 1e-9);  // a single-cell average is a direct reading
  EXPECT_EQ(qp.rowCount(), 1);
  EXPECT_EQ(qp.readingCount(), 5);
  qp.addAverage({3, 1, 2}, 0.4, 1e-9);
  qp.addAverage({1, 2, 3}, 0.4, 1e-9);  // same set, other order
  qp.addDirect(9, 0.30, 1e-9);
  qp.addDirect(9, 0.32, 1e-9, 3);  // conflicts: averaged with weights 1 and 3 -> 0.315
  EXPECT_EQ(qp.rowCount(), 3);
  EXPECT_EQ(qp.variableCount(), 5);
  const std::vector<double> x = qp.projectedMean();
  EXPECT_NEAR(x[5], 0.7, 1e-6);
  EXPECT_NEAR(x[9], 0.315, 1e-6);
  EXPECT_NEAR((x[1] + x[2] + x[3]) / 3.0, 0.4, 1e-6);
  for (int j : {1, 2, 3}) EXPECT_NEAR(x[static_cast<std::size_t>(j)], 0.4, 1e-6);  // least norm from 0.2: equal split
  for (int j : {0, 4, 6, 7, 8, 10, 15}) EXPECT_DOUBLE_EQ(x[static_cast<std::size_t>(j)], 0.2) << "untouched cell " << j;
  EXPECT_EQ(qp.lastSolve().status, 0);
  EXPECT_EQ(qp.lastSolve().variables, 5);
}

TEST(QpDecoderTest, NoReadingsGiveThePriorAndBadReadingsThrow) {
  QpDecoder qp(GridShape{3, 3}, 0.25);
  EXPECT_EQ(qp.projectedMean(), std::vector<double>(9, 0.25));
  EXPECT_THROW(qp.addDirect(9, 0.5, 1e-9), std::out_of_range);
  EXPECT_THROW(qp.addDirect(0, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(qp.addAverage({}, 0.5, 1e-9), std::invalid_argument);
  EXPECT_THROW(qp.addAverage({1, 1}, 0.5, 1e-9), std::invalid_argument);
  EXPECT_THROW(qp.addAverage({1, -1}, 0.5, 1e-9), std::out_of_range);
  EXPECT_THROW(qp.addDirect(0, std::nan(""), 1e-9), std::invalid_argument);
  EXPECT_EQ(qp.rowCount(), 0);
}

// A direct reading just outside [0, 1] (noise on a cell whose truth is 0) makes the hard
// equality problem infeasible; the elastic form returns the bound.
TEST(QpDecoderTest, ReadingsOutsideTheBoxAreHandled) {
  QpDecoder elastic(GridShape{1, 2}, 0.5);
  elastic.addDirect(0, -3e-5, 1e-9);
  elastic.addDirect(1, 1.0 + 3e-5, 1e-9);
  const std::vector<double> x = elastic.projectedMean();
  EXPECT_NEAR(x[0], 0.0, 1e-9);
  EXPECT_NEAR(x[1], 1.0, 1e-9);
  QpDecoder exact(GridShape{1, 2}, 0.5, withEquality(Eq::Exact));  // clamps row values into [0, 1]
  exact.addDirect(0, -3e-5, 1e-9);
  exact.addDirect(1, 1.0 + 3e-5, 1e-9);
  const std::vector<double> y = exact.projectedMean();
  EXPECT_NEAR(y[0], 0.0, 1e-9);
  EXPECT_NEAR(y[1], 1.0, 1e-9);
}

// Dependent AND inconsistent rows (as quantisation makes them): the hard-equality form is
// infeasible and must say so with Ipopt's status; the elastic form returns the least-squares
// compromise (rows weighted by their reading counts).
TEST(QpDecoderTest, InconsistentRowsThrowInExactFormAndAreReconciledInElasticForm) {
  auto feedRows = [](QpDecoder& qp) {
    qp.addDirect(0, 0.2, 1e-9);
    qp.addDirect(1, 0.4, 1e-9);
    qp.addAverage({0, 1}, 0.31, 1e-9);  // the mean of the two readings is 0.30
  };
  QpDecoder exact(GridShape{1, 2}, 0.5, withEquality(Eq::Exact));
  feedRows(exact);
  try {
    exact.projectedMean();
    ADD_FAILURE() << "the exact form solved an inconsistent system";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("status"), std::string::npos) << e.what();
    EXPECT_NE(exact.lastSolve().status, 0);
  }
  // The consistent version (more rows than cells, one dependent) solves in both forms.
  for (Eq eq : {Eq::Exact, Eq::Elastic}) {
    QpDecoder qp(GridShape{1, 2}, 0.5, withEquality(eq));
    qp.addDirect(0, 0.2, 1e-9);
    qp.addDirect(1, 0.4, 1e-9);
    qp.addAverage({0, 1}, 0.3, 1e-9);
    const std::vector<double> y = qp.projectedMean();
    EXPECT_NEAR(y[0], 0.2, 1e-6);
    EXPECT_NEAR(y[1], 0.4, 1e-6);
  }
  QpDecoder elastic(GridShape{1, 2}, 0.5);
  feedRows(elastic);
  const std::vector<double> x = elastic.projectedMean();
  // min (x0 - 0.2)^2 + (x1 - 0.4)^2 + ((x0 + x1) / 2 - 0.31)^2: both move up by 0.01 / 3.
  EXPECT_NEAR(x[0], 0.2 + 0.01 / 3.0, 1e-6);
  EXPECT_NEAR(x[1], 0.4 + 0.01 / 3.0, 1e-6);
}

// ----------------------------------------------------------------------------------------------
// (c) The real codebook: all 16 templates at one position and some at neighbouring positions,
// the Actor's repeated direct readings of a window inside, repeated abstractions. Many rows are
// duplicates or linearly dependent (row means + column means + window mean...).
struct TemplateHistory {
  GridShape grid{40, 40};
  GridMap truth;
  std::vector<AbstractionRow> rows;  // every reading as a row, duplicates included
};

TemplateHistory templateHistory() {
  TemplateHistory h;
  h.truth = testing::ridgeWorld(h.grid.rows, h.grid.cols, 3);
  const Codebook codebook = Codebook::load(std::string(MAPCOMM_SOURCE_DIR) + "/scenarios/templates/sensor15x15-16.txt");
  EXPECT_EQ(codebook.size(), 16);
  for (int theta = 0; theta < codebook.size(); ++theta) {
    for (const AbstractionRow& r : abstractionRows(h.grid, codebook, theta, Cell{20, 20})) h.rows.push_back(r);
    for (const AbstractionRow& r : abstractionRows(h.grid, codebook, theta, Cell{20, 20})) h.rows.push_back(r);  // sent twice
  }
  for (int theta : {1, 2, 3, 5, 8})
    for (const Cell& centre : {Cell{20, 23}, Cell{24, 20}, Cell{3, 4}})  // overlapping, one clipped at the edge
      for (const AbstractionRow& r : abstractionRows(h.grid, codebook, theta, centre)) h.rows.push_back(r);
  for (int step = 0; step < 4; ++step)  // the Actor's 5 x 5 window, moving, measured every step
    for (int j : windowCells(h.grid, WindowShape{5, 5}, Cell{18, 17 + step})) h.rows.push_back(AbstractionRow{{j}});
  return h;
}

double maxResidual(const std::vector<AbstractionRow>& rows, const std::vector<double>& o, const std::vector<double>& x) {
  const std::vector<double> ax = applyRows(rows, x);
  double worst = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) worst = std::max(worst, std::abs(ax[i] - o[i]));
  return worst;
}

TEST(QpDecoderTest, DuplicateAndDependentTemplateRowsSolveAndSatisfyTheConstraints) {
  const TemplateHistory h = templateHistory();
  const std::vector<double> o = applyRows(h.rows, h.truth.values());  // consistent (noise-free, unquantised)
  for (Eq eq : {Eq::Elastic, Eq::Exact}) {
    QpDecoder qp(h.grid, 0.5, withEquality(eq));
    for (std::size_t i = 0; i < h.rows.size(); ++i) qp.addAverage(h.rows[i].cells, o[i], 1e-9);
    EXPECT_LT(qp.rowCount(), static_cast<int>(h.rows.size()));  // duplicates merged
    std::vector<double> x;
    ASSERT_NO_THROW(x = qp.projectedMean()) << (eq == Eq::Exact ? "exact" : "elastic");
    EXPECT_LT(maxResidual(h.rows, o, x), 1e-6) << (eq == Eq::Exact ? "exact" : "elastic");
    EXPECT_GE(*std::min_element(x.begin(), x.end()), 0.0);
    EXPECT_LE(*std::max_element(x.begin(), x.end()), 1.0);
    // The full-resolution template pins the centre window to the truth.
    for (int j : windowCells(h.grid, WindowShape{15, 15}, Cell{20, 20}))
      EXPECT_NEAR(x[static_cast<std::size_t>(j)], h.truth.at(j), 1e-6);
    std::cout << "[ info ] " << (eq == Eq::Exact ? "exact  " : "elastic") << ": " << h.rows.size() << " readings -> "
              << qp.rowCount() << " rows over " << qp.variableCount() << " cells, " << qp.lastSolve().iterations
              << " Ipopt iterations, " << qp.lastSolve().milliseconds << " ms" << std::endl;
  }
}

TEST(QpDecoderTest, QuantisedInconsistentTemplateRowsStillSolveInTheElasticForm) {
  const TemplateHistory h = templateHistory();
  const Quantizer quantizer(12);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, std::sqrt(1e-9));
  std::vector<double> o = applyRows(h.rows, h.truth.values());
  for (std::size_t i = 0; i < o.size(); ++i)  // what the Actor sees: quantised abstractions, noisy readings
    o[i] = h.rows[i].cells.size() > 1 ? quantizer.decode(quantizer.encode(o[i] + noise(rng))) : o[i] + noise(rng);
  QpDecoder qp(h.grid, 0.5);
  for (std::size_t i = 0; i < h.rows.size(); ++i) qp.addAverage(h.rows[i].cells, o[i], 1e-9);
  std::vector<double> x;
  ASSERT_NO_THROW(x = qp.projectedMean());
  const double step = 1.0 / 4095.0;
  EXPECT_LT(maxResidual(h.rows, o, x), step);  // a least-squares compromise within one quantisation step
  for (int j : windowCells(h.grid, WindowShape{15, 15}, Cell{20, 20}))
    EXPECT_NEAR(x[static_cast<std::size_t>(j)], h.truth.at(j), step);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), 0.0);
  EXPECT_LE(*std::max_element(x.begin(), x.end()), 1.0);
}

// ----------------------------------------------------------------------------------------------
// (d) A noise-free in-process AS run with the QP decoder reaches the goal, at a cost close to
// the Kalman decoder's (the paper: the two decoders give similar accumulated costs).
TEST(QpDecoderTest, NoiseFreeInProcessRunReachesTheGoalLikeKalman) {
  const auto folder = std::filesystem::temp_directory_path() / ("mapcomm-qp-" + std::to_string(::getpid()));
  const io::LoadedScenario loaded = io::loadScenario(
      testing::writeTinyScenario(folder), {"actor.noise_variance=1e-9", "channel.noise_variance=1e-9"});
  std::filesystem::remove_all(folder);
  const InProcessResult kalman =
      runInProcess(loaded.scenario, loaded.map, loaded.codebook(), Framework::AbstractionSelection, 1);
  const InProcessResult qp =
      runInProcess(loaded.scenario, loaded.map, loaded.codebook(), Framework::AbstractionSelection, 1, qpDecoderFactory());
  EXPECT_TRUE(kalman.summary.reachedGoal);
  EXPECT_TRUE(qp.summary.reachedGoal);
  double kalmanMs = 0.0, qpMs = 0.0;
  for (const StepRecord& s : kalman.steps) kalmanMs += s.decoderMs;
  for (const StepRecord& s : qp.steps) qpMs += s.decoderMs;
  std::cout << "[ info ] noise-free tiny AS run, seed 1: kalman cost " << kalman.summary.accumulatedCost << " in "
            << kalman.summary.steps << " steps (" << kalman.summary.bitsTotal << " bits, decoder "
            << kalmanMs / kalman.summary.steps << " ms/step); qp cost " << qp.summary.accumulatedCost << " in "
            << qp.summary.steps << " steps (" << qp.summary.bitsTotal << " bits, decoder " << qpMs / qp.summary.steps
            << " ms/step)" << std::endl;
  // Robust: similar cost (within 10 %); the estimates agree where the Actor walked.
  EXPECT_NEAR(qp.summary.accumulatedCost, kalman.summary.accumulatedCost, 0.1 * kalman.summary.accumulatedCost);
  for (int j : qp.actorTraversed)
    EXPECT_NEAR(qp.finalEstimate[static_cast<std::size_t>(j)], loaded.map.at(j), 1e-3) << "cell " << j;
}

}  // namespace
}  // namespace mapcomm
