#pragma once
// The Actor's path planner (the paper's equations 7-8) made incremental: D* Lite (Koenig and
// Likhachev, "D* Lite", AAAI 2002) on the 4-connected grid. The search runs backwards from the
// goal, so that when the start moves (the Actor steps) and a few cells' estimates change (new
// readings) only the affected part of the search is repaired. The path cost equals a fresh
// Dijkstra's (PathPlanner) at every call, up to rounding (tests/core/IncrementalPlannerTest.cpp).
//
// Vertex costs are cellCost() of the projected estimate; g(u) is the cost of the cheapest path
// from u to the goal, counting every entered cell (the goal too, the start not). The heuristic is
// a * (Manhattan distance to the start): every cell costs at least a, so it is consistent.
//
// Tie-breaking (deterministic, but not PathPlanner's): the path is read off from the start by
// entering, at each cell, the neighbour with the smallest c(v) + g(v); equal values go to a
// settled (consistent) cell, then to the first of up, down, left, right. So the path may differ
// from PathPlanner's among equal-cost paths (the Mars AS run changes: see the perf report). A
// goal move discards the search and starts a new one from the new goal. Should a path ever read
// off an unsettled cell (rounding in the keys), plan() searches afresh from the goal.
#include <cstdint>
#include <vector>

#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/PathPlanner.hpp"

namespace mapcomm {

class IncrementalPlanner {
 public:
  /// Every cell's projected estimate starts at `priorEstimate` (in [0, 1]).
  IncrementalPlanner(GridShape grid, PlannerParams params, double priorEstimate);

  /// The projected estimate at `cell` (on the map) is now `estimate` (in [0, 1]). The repair
  /// happens in the next plan().
  void setEstimate(int cell, double estimate);

  /// Cheapest path from start to goal over the current estimates. Start or goal off the map is
  /// a precondition violation (std::out_of_range).
  PlanResult plan(const Cell& start, const Cell& goal);

  /// Bytes held per map cell (g, rhs, vertex cost, queue position, a flag); the queue's
  /// entries (the inconsistent cells) come on top.
  static constexpr int bytesPerCell() { return 3 * sizeof(double) + sizeof(int) + sizeof(char); }
  /// Vertices expanded by the last plan() (for benchmarks).
  long long lastExpansions() const { return lastExpansions_; }

 private:
  struct Key {
    double primary;    // min(g, rhs) + a * (Manhattan(start, u) + km), km in cells
    double secondary;  // min(g, rhs)
    int cell;          // ties: lower index first
    bool operator>(const Key& o) const {
      if (primary != o.primary) return primary > o.primary;
      if (secondary != o.secondary) return secondary > o.secondary;
      return cell > o.cell;
    }
  };
  long long distance(int a, int b) const;  // Manhattan distance, cells
  Key keyOf(int cell) const;
  bool keyLess(double p1, double s1, double p2, double s2) const { return p1 < p2 || (p1 == p2 && s1 < s2); }
  void restart(int goal);
  void updateVertex(int cell);  // recompute rhs(cell) from its neighbours, then requeue
  void requeue(int cell);       // in the queue iff inconsistent (g != rhs)
  void computeShortestPath();
  /// Reads the path off g from start_ to `target`; false if it would enter an unsettled cell.
  bool extractPath(int target, PlanResult& result) const;
  // The queue: a binary min-heap of keys with each cell's position in it, so that a cell's key
  // is updated in place and a cell that becomes consistent leaves the queue (D* Lite's U).
  void place(int cell);   // insert, or update the key of, `cell`
  void remove(int cell);  // if queued
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);
  void swapEntries(std::size_t i, std::size_t j);
  int neighbours(int cell, int out[4]) const;  // up, down, left, right, in-map; returns count

  GridShape grid_;
  PlannerParams params_;
  std::vector<double> cost_;  // c(v), cost of entering v
  std::vector<double> g_, rhs_;
  std::vector<int> position_;  // index in heap_, or -1 if not queued
  std::vector<Key> heap_;
  std::vector<int> changed_;  // cells whose cost changed since the last plan()
  std::vector<char> changedFlag_;
  int start_ = -1, goal_ = -1, lastStart_ = -1;
  long long kmCells_ = 0;  // D* Lite's k_m: the start's moves so far, in cells
  long long lastExpansions_ = 0;
};

}  // namespace mapcomm
