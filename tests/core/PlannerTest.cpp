// The fresh Dijkstra planner against brute force (Bellman-Ford) on small random grids.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "TestWorlds.hpp"
#include "mapcomm/core/PathPlanner.hpp"

namespace mapcomm {
namespace {

double bruteForceCost(const GridShape& grid, const std::vector<double>& estimate, const PlannerParams& params, int source,
                      int target) {
  const int n = grid.cellCount();
  std::vector<double> best(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  best[static_cast<std::size_t>(source)] = 0.0;
  for (int round = 0; round < n; ++round) {
    bool changed = false;
    for (int u = 0; u < n; ++u) {
      if (best[static_cast<std::size_t>(u)] == std::numeric_limits<double>::infinity()) continue;
      const Cell c = grid.cellAt(u);
      const Cell next[4] = {{c.row - 1, c.col}, {c.row + 1, c.col}, {c.row, c.col - 1}, {c.row, c.col + 1}};
      for (const Cell& v : next) {
        if (!grid.contains(v)) continue;
        const int vi = grid.index(v);
        const double candidate = best[static_cast<std::size_t>(u)] + cellCost(estimate[static_cast<std::size_t>(vi)], params, n);
        if (candidate < best[static_cast<std::size_t>(vi)] - 1e-15) {
          best[static_cast<std::size_t>(vi)] = candidate;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  return best[static_cast<std::size_t>(target)];
}

TEST(PlannerTest, CostEqualsBruteForceOnRandomGrids) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> size(2, 9);
    const GridShape grid{size(rng), size(rng)};
    std::uniform_real_distribution<double> value(0.0, 1.0);
    std::vector<double> estimate(static_cast<std::size_t>(grid.cellCount()));
    for (double& v : estimate) v = value(rng);
    const PlannerParams params{0.5, 0.025};
    std::uniform_int_distribution<int> cell(0, grid.cellCount() - 1);
    const int s = cell(rng), g = cell(rng);
    PathPlanner planner(grid, params);
    const PlanResult result = planner.plan(estimate, grid.cellAt(s), grid.cellAt(g));
    ASSERT_EQ(result.status, PlanStatus::Found);
    EXPECT_NEAR(result.cost, bruteForceCost(grid, estimate, params, s, g), 1e-9);
    // The path is 4-connected from start to goal and its cost is the reported one.
    ASSERT_FALSE(result.path.empty());
    EXPECT_EQ(result.path.front(), s);
    EXPECT_EQ(result.path.back(), g);
    double sum = 0.0;
    for (std::size_t i = 1; i < result.path.size(); ++i) {
      const Cell a = grid.cellAt(result.path[i - 1]), b = grid.cellAt(result.path[i]);
      EXPECT_EQ(std::abs(a.row - b.row) + std::abs(a.col - b.col), 1);
      sum += cellCost(estimate[static_cast<std::size_t>(result.path[i])], params, grid.cellCount());
    }
    EXPECT_NEAR(sum, result.cost, 1e-9);
    // Deterministic: the same call gives the same path.
    EXPECT_EQ(planner.plan(estimate, grid.cellAt(s), grid.cellAt(g)).path, result.path);
  }
}

// The paper's vertex cost, as literal values (the brute force above shares cellCost with the
// planner, so it cannot see a wrong formula): c(p) = x + a for x <= epsilon, N (epsilon + a) above.
TEST(PlannerTest, CellCostIsThePapersFormula) {
  const PlannerParams params{0.5, 0.025};  // epsilon, a
  EXPECT_DOUBLE_EQ(cellCost(0.0, params, 25), 0.025);
  EXPECT_DOUBLE_EQ(cellCost(0.1, params, 25), 0.125);
  EXPECT_DOUBLE_EQ(cellCost(0.5, params, 25), 0.525);    // at epsilon: still feasible
  EXPECT_DOUBLE_EQ(cellCost(0.5001, params, 25), 13.125);  // 25 x (0.5 + 0.025)
  EXPECT_DOUBLE_EQ(cellCost(1.0, params, 25), 13.125);   // the same for every infeasible value
  EXPECT_DOUBLE_EQ(cellCost(1.0, params, 400), 210.0);   // N is the cell count
  const PlannerParams defaults;  // epsilon 0.201, a 0.025
  EXPECT_DOUBLE_EQ(cellCost(0.2, defaults, 100), 0.225);
  EXPECT_DOUBLE_EQ(cellCost(0.3, defaults, 100), 22.6);
}

TEST(PlannerTest, AvoidsCellsAboveEpsilonWhenADetourExists) {
  // A wall of 1.0 with a gap at the bottom row: the path goes through the gap.
  const GridShape grid{5, 5};
  std::vector<double> estimate(25, 0.1);
  for (int r = 0; r < 4; ++r) estimate[static_cast<std::size_t>(r * 5 + 2)] = 1.0;
  PathPlanner planner(grid, PlannerParams{0.5, 0.025});
  const PlanResult result = planner.plan(estimate, Cell{0, 0}, Cell{0, 4});
  for (int j : result.path) EXPECT_LE(estimate[static_cast<std::size_t>(j)], 0.5);
  EXPECT_EQ(result.path.size(), 13u);  // down 4, across 4, up 4, plus the start
}

TEST(PlannerTest, StartEqualsGoalAndOffMapInput) {
  const GridShape grid{3, 3};
  PathPlanner planner(grid, PlannerParams{});
  const std::vector<double> estimate(9, 0.1);
  const PlanResult here = planner.plan(estimate, Cell{1, 1}, Cell{1, 1});
  EXPECT_EQ(here.status, PlanStatus::Found);
  EXPECT_EQ(here.path.size(), 1u);
  EXPECT_THROW(planner.plan(estimate, Cell{3, 0}, Cell{1, 1}), std::out_of_range);
}

}  // namespace
}  // namespace mapcomm
