#pragma once
// The Actor's path planner (the paper's equations 7-8): Dijkstra on the 4-connected grid.
#include <utility>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// Which of several equal-cost paths the Actor's planner returns (the cost is the same).
enum class PlannerTies {
  /// PathPlanner's own (Dijkstra's queue order): the published results. The incremental planner
  /// reproduces it with a forward search over every cell of every equal-cost path, which on
  /// large uniform regions is most of the region between start and goal.
  Dijkstra,
  /// The incremental planner's own: from the start, always the neighbour with the least cost to
  /// go, c(v) + g(v) (ties to the lower cell index). O(path length) per plan; for large maps.
  CostToGo,
};

struct PlannerParams {
  double epsilon = 0.201;  // feasibility threshold on the estimate, x_hat0 < epsilon <= 1
  double a = 0.025;        // constant movement penalty per entered cell
  PlannerTies ties = PlannerTies::Dijkstra;  // the scenario key planner.ties
};

/// Vertex cost c(p) = x_hat_p + a if x_hat_p <= epsilon, else N (epsilon + a), N = cell count.
double cellCost(double estimate, const PlannerParams& params, int cellCount);

enum class PlanStatus { Found, NoPath };

struct PlanResult {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<int> path;  // linear indices, start first, goal last (empty if NoPath)
  double cost = 0.0;      // sum of c(p) over the path's cells after the start
};

/// Dijkstra from start to goal over the projected estimate (values in [0, 1]).
/// Ties are broken deterministically: the queue orders by (cost, cell index) and a cell's
/// predecessor changes only on a strictly smaller cost; neighbours are visited up, down, left,
/// right. A start or goal off the map is a precondition violation (std::out_of_range).
class PathPlanner {
 public:
  PathPlanner(GridShape grid, PlannerParams params);
  PlanResult plan(const std::vector<double>& estimate, const Cell& start, const Cell& goal);

 private:
  GridShape grid_;
  PlannerParams params_;
  std::vector<double> distance_;
  std::vector<int> parent_;
  std::vector<int> visitedStamp_;
  int stamp_ = 0;
  using Entry = std::pair<double, int>;
  std::vector<Entry> heap_;
};

}  // namespace mapcomm
