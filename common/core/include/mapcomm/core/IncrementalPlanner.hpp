#pragma once
// The Actor's path planner (the paper's equations 7-8) made incremental: D* Lite (Koenig and
// Likhachev, "D* Lite", AAAI 2002) on the 4-connected grid. The search runs backwards from the
// goal, so that when the start moves (the Actor steps) and a few cells' estimates change (new
// readings) only the affected part of the search is repaired.
//
// Vertex costs are cellCost() of the projected estimate; g(u) is the cost of the cheapest path
// from u to the goal, counting every entered cell (the goal too, the start not). The heuristic is
// a * (Manhattan distance to the start): every cell costs at least a, so it is consistent.
//
// The path and its cost are PathPlanner's, bit for bit (tests/core/IncrementalPlannerTest.cpp
// compares both with a fresh PathPlanner): equal-cost paths are common (every cell of an
// unobserved region costs the same), and which of them PathPlanner returns depends on its
// floating-point sums d(u) + c(v) accumulated from the start and on its queue order (d, cell).
// So after the backward repair a forward search from the start, guided by g (A* with the exact
// cost-to-go as its bound), forms those very sums on every cell within a margin of an optimal
// path, and the path is read back from the goal with PathPlanner's rule: v's predecessor is, of
// its neighbours u with d(u) + c(v) == d(v), the one with the least (d(u), u), the first
// PathPlanner's queue would have taken. The cost reported is PathPlanner's d(goal). Should the
// guided search ever fail to read a path back, an unguided one (PathPlanner's Dijkstra) does.
// A goal move discards the backward search and starts a new one from the new goal.
// With PlannerTies::CostToGo (planner.ties: cost-to-go) the forward search is skipped: the path
// descends g from the start, one of the equal-cost paths, not necessarily PathPlanner's; its
// cost equals PathPlanner's up to the rounding of the sums.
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

  /// Bytes held per map cell (g, rhs, vertex cost, queue position, a flag, the forward
  /// search's distance, parent and stamp); the queues' entries come on top.
  static constexpr int bytesPerCell() {
    return 3 * sizeof(double) + sizeof(int) + sizeof(char) + sizeof(double) + sizeof(int) + sizeof(unsigned);
  }
  /// Vertices expanded by the last plan() (for benchmarks).
  long long lastExpansions() const { return lastExpansions_; }
  /// Vertices expanded by the last plan()'s forward search (for benchmarks).
  long long lastForwardExpansions() const { return lastForwardExpansions_; }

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
  /// Forward search from start_ to `target` with PathPlanner's sums, guided by g or (guided =
  /// false) not at all, and PathPlanner's path read back; false if no path could be read back.
  bool forwardPath(int target, bool guided, PlanResult& result);
  /// PlannerTies::CostToGo: from start_ down g to `target` (least c(v) + g(v), ties to the
  /// lower cell); false if g does not fall strictly all the way.
  bool descendPath(int target, PlanResult& result);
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
  long long lastForwardExpansions_ = 0;
  // The forward search: d(v) from the start, valid where forwardSeen_ == forwardStamp_.
  struct ForwardEntry {
    double priority;  // d(v) + bound(v)
    double distance;  // d(v) when queued
    int cell;
  };
  std::vector<double> forward_;
  std::vector<int> parent_;  // the unguided search's predecessors (PathPlanner's), valid where seen
  std::vector<unsigned> forwardSeen_;
  unsigned forwardStamp_ = 0;
  std::vector<ForwardEntry> forwardHeap_;
};

}  // namespace mapcomm
