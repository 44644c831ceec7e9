#include "mapcomm/core/PathPlanner.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <utility>

namespace mapcomm {

double cellCost(double estimate, const PlannerParams& params, int cellCount) {
  return estimate <= params.epsilon ? estimate + params.a : cellCount * (params.epsilon + params.a);
}

PathPlanner::PathPlanner(GridShape grid, PlannerParams params)
    : grid_(grid),
      params_(params),
      distance_(static_cast<std::size_t>(grid.cellCount())),
      parent_(static_cast<std::size_t>(grid.cellCount())),
      visitedStamp_(static_cast<std::size_t>(grid.cellCount()), 0) {}

PlanResult PathPlanner::plan(const std::vector<double>& estimate, const Cell& start, const Cell& goal) {
  if (!grid_.contains(start)) throw std::out_of_range("planner: start " + toString(start) + " is off the map");
  if (!grid_.contains(goal)) throw std::out_of_range("planner: goal " + toString(goal) + " is off the map");
  ++stamp_;  // visitedStamp_ == stamp_ marks cells whose distance_ is valid in this call
  const int n = grid_.cellCount();
  const int source = grid_.index(start);
  const int target = grid_.index(goal);
  // A binary min-heap on (cost, cell) in a member buffer, reused across calls.
  std::vector<Entry>& queue = heap_;
  queue.clear();
  const auto later = std::greater<Entry>();
  distance_[static_cast<std::size_t>(source)] = 0.0;
  parent_[static_cast<std::size_t>(source)] = -1;
  visitedStamp_[static_cast<std::size_t>(source)] = stamp_;
  queue.emplace_back(0.0, source);
  bool reached = false;
  while (!queue.empty()) {
    std::pop_heap(queue.begin(), queue.end(), later);
    const auto [d, u] = queue.back();
    queue.pop_back();
    if (d > distance_[static_cast<std::size_t>(u)]) continue;  // stale entry
    if (u == target) {
      reached = true;
      break;
    }
    const int row = u / grid_.cols;
    const int col = u % grid_.cols;
    const int neighbours[4] = {row > 0 ? u - grid_.cols : -1, row + 1 < grid_.rows ? u + grid_.cols : -1,
                               col > 0 ? u - 1 : -1, col + 1 < grid_.cols ? u + 1 : -1};
    for (int v : neighbours) {
      if (v < 0) continue;
      const double candidate = d + cellCost(estimate[static_cast<std::size_t>(v)], params_, n);
      const std::size_t vs = static_cast<std::size_t>(v);
      if (visitedStamp_[vs] != stamp_ || candidate < distance_[vs]) {
        visitedStamp_[vs] = stamp_;
        distance_[vs] = candidate;
        parent_[vs] = u;
        queue.emplace_back(candidate, v);
        std::push_heap(queue.begin(), queue.end(), later);
      }
    }
  }
  PlanResult result;
  if (!reached) return result;
  result.status = PlanStatus::Found;
  result.cost = distance_[static_cast<std::size_t>(target)];
  for (int v = target; v != -1; v = parent_[static_cast<std::size_t>(v)]) result.path.push_back(v);
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace mapcomm
