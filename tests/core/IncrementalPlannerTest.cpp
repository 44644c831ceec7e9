// The incremental planner (D* Lite) against a fresh Dijkstra (PathPlanner) at every step of
// random missions: window updates of the estimate, start moves along the plan and jumps, and
// goal moves. The planner must return PathPlanner's path, cell for cell, and its cost, bit for
// bit; the missions with estimates from a few values make equal-cost paths the rule.
#include <gtest/gtest.h>

#include <random>

#include "TestWorlds.hpp"
#include "mapcomm/core/IncrementalPlanner.hpp"
#include "mapcomm/core/PathPlanner.hpp"

namespace mapcomm {
namespace {

void expectValidPath(const GridShape& grid, const std::vector<double>& estimate, const PlannerParams& params,
                     const PlanResult& result, int start, int goal) {
  ASSERT_EQ(result.status, PlanStatus::Found);
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.path.front(), start);
  EXPECT_EQ(result.path.back(), goal);
  double sum = 0.0;
  for (std::size_t i = 1; i < result.path.size(); ++i) {
    const Cell a = grid.cellAt(result.path[i - 1]), b = grid.cellAt(result.path[i]);
    ASSERT_EQ(std::abs(a.row - b.row) + std::abs(a.col - b.col), 1) << "at path cell " << i;
    sum += cellCost(estimate[static_cast<std::size_t>(result.path[i])], params, grid.cellCount());
  }
  EXPECT_NEAR(sum, result.cost, 1e-9 * std::max(1.0, sum));
}

// One random mission on a grid of sides in [minSide, maxSide]; `draw` gives a new estimate.
// With PlannerTies::Dijkstra the path must be PathPlanner's and the cost bit-equal; with CostToGo
// any valid path whose cost equals PathPlanner's to rounding. `a` is the movement penalty.
template <class Draw>
void runMission(std::uint64_t seed, int minSide, int maxSide, double prior, Draw draw,
                PlannerTies ties = PlannerTies::Dijkstra, double a = 0.025) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> size(minSide, maxSide);
  const GridShape grid{size(rng), size(rng)};
  const PlannerParams params{0.5, a, ties};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> estimate(static_cast<std::size_t>(grid.cellCount()), prior);
  IncrementalPlanner planner(grid, params, prior);
  PathPlanner reference(grid, params);
  std::uniform_int_distribution<int> anyCell(0, grid.cellCount() - 1), window(0, 3);
  int start = anyCell(rng), goal = anyCell(rng);
  for (int step = 0; step < 40; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    // New readings: a window of changed estimates around a random cell, some tiny changes.
    const Cell centre = grid.cellAt(anyCell(rng));
    const int half = window(rng);
    for (int r = centre.row - half; r <= centre.row + half; ++r)
      for (int c = centre.col - half; c <= centre.col + half; ++c) {
        if (!grid.contains(Cell{r, c})) continue;
        const int j = grid.index(Cell{r, c});
        double& x = estimate[static_cast<std::size_t>(j)];
        x = unit(rng) < 0.3 ? std::min(1.0, std::max(0.0, x + 1e-12 * (unit(rng) - 0.5))) : draw(rng);
        planner.setEstimate(j, x);
      }
    const double event = unit(rng);
    if (event < 0.1) goal = anyCell(rng);
    else if (event < 0.2) start = anyCell(rng);
    const PlanResult got = planner.plan(grid.cellAt(start), grid.cellAt(goal));
    const PlanResult expected = reference.plan(estimate, grid.cellAt(start), grid.cellAt(goal));
    ASSERT_EQ(expected.status, PlanStatus::Found);
    expectValidPath(grid, estimate, params, got, start, goal);
    if (ties == PlannerTies::Dijkstra) {
      ASSERT_EQ(got.path, expected.path);
      ASSERT_EQ(got.cost, expected.cost);
    } else {
      ASSERT_NEAR(got.cost, expected.cost, 1e-9 * std::max(1.0, expected.cost));
    }
    if (got.path.size() > 1) start = got.path[1];  // the Actor's move along its plan
  }
}

TEST(IncrementalPlannerTest, PathAndCostOfFreshDijkstraAtEveryStepOfRandomMissions) {
  std::uniform_real_distribution<double> value(0.0, 1.0);
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    runMission(seed, 2, 28, 0.2, [&](std::mt19937_64& rng) { return value(rng); });
  }
}

TEST(IncrementalPlannerTest, PathOfFreshDijkstraAmongManyEqualCostPaths) {
  // Estimates from four values (0 costs a exactly, 0.7 is infeasible): most start-goal pairs
  // have many equal-cost paths, whose floating-point sums differ by rounding only.
  const double levels[4] = {0.0, 0.1, 0.3, 0.7};
  std::uniform_int_distribution<int> level(0, 3);
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    runMission(seed, 10, 45, seed % 2 == 0 ? 0.1 : 0.0, [&](std::mt19937_64& rng) { return levels[level(rng)]; });
  }
}

TEST(IncrementalPlannerTest, PathOfFreshDijkstraWithoutMovementPenalty) {
  // a = 0 (allowed: planner.a >= 0): zero-estimate cells cost nothing, so distances tie along
  // paths and PathPlanner takes equal distances off its queue out of index order.
  const double levels[4] = {0.0, 0.1, 0.3, 0.7};
  std::uniform_int_distribution<int> level(0, 3);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    runMission(seed, 5, 30, 0.0, [&](std::mt19937_64& rng) { return levels[level(rng)]; }, PlannerTies::Dijkstra, 0.0);
  }
}

TEST(IncrementalPlannerTest, CostToGoTiesGiveFreshDijkstrasCostAtEveryStep) {
  std::uniform_real_distribution<double> value(0.0, 1.0);
  const double levels[4] = {0.0, 0.1, 0.3, 0.7};
  std::uniform_int_distribution<int> level(0, 3);
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(testing::seedMessage(seed));
    runMission(seed, 2, 28, 0.2, [&](std::mt19937_64& rng) { return value(rng); }, PlannerTies::CostToGo);
    runMission(seed, 10, 45, 0.0, [&](std::mt19937_64& rng) { return levels[level(rng)]; }, PlannerTies::CostToGo);
    // a = 0: zero-estimate cells cost nothing, g has flat steps, the descent hands over.
    runMission(seed, 10, 30, 0.0, [&](std::mt19937_64& rng) { return levels[level(rng)]; }, PlannerTies::CostToGo, 0.0);
  }
}

TEST(IncrementalPlannerTest, CostToGoTiesSkipTheForwardSearch) {
  // A uniform map: every monotone path ties. Dijkstra's tie rule explores the whole rectangle
  // between start and goal forwards; cost-to-go descends g along one path.
  const GridShape grid{60, 80};
  const Cell start{5, 3}, goal{50, 70};
  IncrementalPlanner dijkstra(grid, PlannerParams{0.5, 0.025, PlannerTies::Dijkstra}, 0.2);
  IncrementalPlanner descent(grid, PlannerParams{0.5, 0.025, PlannerTies::CostToGo}, 0.2);
  const PlanResult a = dijkstra.plan(start, goal), b = descent.plan(start, goal);
  EXPECT_EQ(b.path.size(), a.path.size());
  EXPECT_NEAR(b.cost, a.cost, 1e-12);
  EXPECT_GT(dijkstra.lastForwardExpansions(), (goal.row - start.row) * (goal.col - start.col) / 2);
  EXPECT_EQ(descent.lastForwardExpansions(), 0);
}

TEST(IncrementalPlannerTest, SameInputsSamePaths) {
  const GridShape grid{17, 23};
  const PlannerParams params{0.201, 0.025};
  const GridMap truth = testing::ridgeWorld(grid.rows, grid.cols, 5);
  IncrementalPlanner a(grid, params, 0.2), b(grid, params, 0.2);
  int start = 0;
  const int goal = grid.cellCount() - 1;
  for (int step = 0; step < 30 && start != goal; ++step) {
    const Cell at = grid.cellAt(start);
    for (int j : windowCells(grid, WindowShape{5, 5}, at)) {
      a.setEstimate(j, truth.at(j));
      b.setEstimate(j, truth.at(j));
    }
    const PlanResult pa = a.plan(at, grid.cellAt(goal)), pb = b.plan(at, grid.cellAt(goal));
    ASSERT_EQ(pa.path, pb.path);
    ASSERT_EQ(pa.cost, pb.cost);
    start = pa.path.size() > 1 ? pa.path[1] : start;
  }
}

TEST(IncrementalPlannerTest, StartEqualsGoalAndOffMapInput) {
  IncrementalPlanner planner(GridShape{3, 3}, PlannerParams{}, 0.1);
  const PlanResult here = planner.plan(Cell{1, 1}, Cell{1, 1});
  EXPECT_EQ(here.status, PlanStatus::Found);
  EXPECT_EQ(here.path, std::vector<int>{4});
  EXPECT_EQ(here.cost, 0.0);
  EXPECT_THROW(planner.plan(Cell{3, 0}, Cell{1, 1}), std::out_of_range);
  EXPECT_THROW(planner.plan(Cell{0, 0}, Cell{0, -1}), std::out_of_range);
}

}  // namespace
}  // namespace mapcomm
