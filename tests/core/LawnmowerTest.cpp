// lawnmowerPositions against a literal path and against a lane-by-lane construction.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>

#include "TestWorlds.hpp"
#include "mapcomm/core/Scenario.hpp"

namespace mapcomm {
namespace {

Cell direction(const std::string& name) {
  if (name == "east") return {0, 1};
  if (name == "west") return {0, -1};
  if (name == "south") return {1, 0};
  return {-1, 0};
}

// Lane by lane: a lane of laneLength cells (laneLength - 1 moves), then laneSpacing moves along
// the shift, and the next lane back the other way.
std::vector<Cell> byLanes(const Cell& start, const LawnmowerPath& path, int count) {
  const Cell lane = direction(path.laneDirection), shift = direction(path.shiftDirection);
  std::vector<Cell> cells{start};
  for (int sign = 1; static_cast<int>(cells.size()) < count; sign = -sign) {
    for (int i = 0; i + 1 < path.laneLength; ++i)
      cells.push_back({cells.back().row + sign * lane.row, cells.back().col + sign * lane.col});
    for (int i = 0; i < path.laneSpacing; ++i) cells.push_back({cells.back().row + shift.row, cells.back().col + shift.col});
  }
  cells.resize(static_cast<std::size_t>(std::max(count, 0)));
  return cells;
}

TEST(Lawnmower, LiteralPath) {
  LawnmowerPath path;
  path.laneLength = 3;
  path.laneSpacing = 2;
  const std::vector<Cell> expected = {{5, 1}, {5, 2}, {5, 3}, {6, 3}, {7, 3}, {7, 2}, {7, 1}, {8, 1}, {9, 1}, {9, 2}};
  const std::vector<Cell> got = lawnmowerPositions({5, 1}, path, 10);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(toString(got[i]), toString(expected[i])) << "step " << i;
}

TEST(Lawnmower, EveryDirectionPairMatchesTheLaneConstruction) {
  const std::uint64_t seed = 31;
  SCOPED_TRACE(testing::seedMessage(seed));
  std::mt19937_64 rng(seed);
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"east", "south"}, {"east", "north"}, {"west", "south"}, {"west", "north"},
      {"south", "east"}, {"south", "west"}, {"north", "east"}, {"north", "west"}};
  for (const auto& [lane, shift] : pairs) {
    for (int round = 0; round < 20; ++round) {
      LawnmowerPath path;
      path.laneDirection = lane;
      path.shiftDirection = shift;
      path.laneLength = 1 + static_cast<int>(rng() % 12);
      path.laneSpacing = 1 + static_cast<int>(rng() % 5);
      const int count = static_cast<int>(rng() % 200);
      const Cell start{static_cast<int>(rng() % 50), static_cast<int>(rng() % 50)};
      SCOPED_TRACE(lane + "/" + shift + " length " + std::to_string(path.laneLength) + " spacing " +
                   std::to_string(path.laneSpacing) + " count " + std::to_string(count));
      const std::vector<Cell> got = lawnmowerPositions(start, path, count);
      const std::vector<Cell> expected = byLanes(start, path, count);
      ASSERT_EQ(got.size(), expected.size());
      std::set<std::pair<int, int>> seen;
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(toString(got[i]), toString(expected[i])) << "step " << i;
        EXPECT_TRUE(seen.insert({got[i].row, got[i].col}).second) << "step " << i << " revisits a cell";
        if (i > 0) {
          EXPECT_EQ(std::abs(got[i].row - got[i - 1].row) + std::abs(got[i].col - got[i - 1].col), 1);
        }
      }
    }
  }
}

TEST(Lawnmower, NoPositionsForNoSteps) {
  EXPECT_TRUE(lawnmowerPositions({0, 0}, LawnmowerPath{}, 0).empty());
  EXPECT_TRUE(lawnmowerPositions({0, 0}, LawnmowerPath{}, -3).empty());
}

TEST(Lawnmower, UnknownDirectionIsRefused) {
  LawnmowerPath path;
  path.laneDirection = "up";
  EXPECT_THROW(lawnmowerPositions({0, 0}, path, 5), std::invalid_argument);
}

}  // namespace
}  // namespace mapcomm
