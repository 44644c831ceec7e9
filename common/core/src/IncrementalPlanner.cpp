#include "mapcomm/core/IncrementalPlanner.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace mapcomm {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

IncrementalPlanner::IncrementalPlanner(GridShape grid, PlannerParams params, double priorEstimate)
    : grid_(grid),
      params_(params),
      cost_(static_cast<std::size_t>(grid.cellCount()), cellCost(priorEstimate, params, grid.cellCount())),
      g_(static_cast<std::size_t>(grid.cellCount()), kInfinity),
      rhs_(static_cast<std::size_t>(grid.cellCount()), kInfinity),
      position_(static_cast<std::size_t>(grid.cellCount()), -1),
      changedFlag_(static_cast<std::size_t>(grid.cellCount()), 0),
      forward_(static_cast<std::size_t>(grid.cellCount()), 0.0),
      parent_(static_cast<std::size_t>(grid.cellCount()), -1),
      forwardSeen_(static_cast<std::size_t>(grid.cellCount()), 0u) {}

void IncrementalPlanner::setEstimate(int cell, double estimate) {
  const std::size_t v = static_cast<std::size_t>(cell);
  const double cost = cellCost(estimate, params_, grid_.cellCount());
  if (cost == cost_[v]) return;
  cost_[v] = cost;
  if (!changedFlag_[v]) {
    changedFlag_[v] = 1;
    changed_.push_back(cell);
  }
}

int IncrementalPlanner::neighbours(int u, int out[4]) const {
  const int row = u / grid_.cols, col = u % grid_.cols;
  int n = 0;
  if (row > 0) out[n++] = u - grid_.cols;
  if (row + 1 < grid_.rows) out[n++] = u + grid_.cols;
  if (col > 0) out[n++] = u - 1;
  if (col + 1 < grid_.cols) out[n++] = u + 1;
  return n;
}

long long IncrementalPlanner::distance(int a, int b) const {
  return std::abs(a / grid_.cols - b / grid_.cols) + std::abs(a % grid_.cols - b % grid_.cols);
}

IncrementalPlanner::Key IncrementalPlanner::keyOf(int cell) const {
  const double m = std::min(g_[static_cast<std::size_t>(cell)], rhs_[static_cast<std::size_t>(cell)]);
  // h + km in whole cells, so that a start move never lowers a key by rounding.
  return Key{m + params_.a * static_cast<double>(distance(cell, start_) + kmCells_), m, cell};
}

void IncrementalPlanner::swapEntries(std::size_t i, std::size_t j) {
  std::swap(heap_[i], heap_[j]);
  position_[static_cast<std::size_t>(heap_[i].cell)] = static_cast<int>(i);
  position_[static_cast<std::size_t>(heap_[j].cell)] = static_cast<int>(j);
}

void IncrementalPlanner::siftUp(std::size_t i) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!(heap_[parent] > heap_[i])) break;
    swapEntries(parent, i);
    i = parent;
  }
}

void IncrementalPlanner::siftDown(std::size_t i) {
  for (;;) {
    const std::size_t left = 2 * i + 1, right = left + 1;
    std::size_t smallest = i;
    if (left < heap_.size() && heap_[smallest] > heap_[left]) smallest = left;
    if (right < heap_.size() && heap_[smallest] > heap_[right]) smallest = right;
    if (smallest == i) return;
    swapEntries(i, smallest);
    i = smallest;
  }
}

void IncrementalPlanner::place(int cell) {
  const Key key = keyOf(cell);
  int& at = position_[static_cast<std::size_t>(cell)];
  if (at < 0) {
    at = static_cast<int>(heap_.size());
    heap_.push_back(key);
    siftUp(heap_.size() - 1);
    return;
  }
  const std::size_t i = static_cast<std::size_t>(at);
  const bool lower = heap_[i] > key;
  heap_[i] = key;
  if (lower) {
    siftUp(i);
  } else {
    siftDown(i);
  }
}

void IncrementalPlanner::remove(int cell) {
  int& at = position_[static_cast<std::size_t>(cell)];
  if (at < 0) return;
  const std::size_t i = static_cast<std::size_t>(at);
  at = -1;
  const std::size_t last = heap_.size() - 1;
  if (i != last) {
    heap_[i] = heap_[last];
    position_[static_cast<std::size_t>(heap_[i].cell)] = static_cast<int>(i);
    heap_.pop_back();
    siftDown(i);
    siftUp(i);
  } else {
    heap_.pop_back();
  }
}

void IncrementalPlanner::restart(int goal) {
  // A new goal changes every g: start over (O(N) fill, no allocation).
  std::fill(g_.begin(), g_.end(), kInfinity);
  std::fill(rhs_.begin(), rhs_.end(), kInfinity);
  for (const Key& entry : heap_) position_[static_cast<std::size_t>(entry.cell)] = -1;
  heap_.clear();
  goal_ = goal;
  kmCells_ = 0;
  lastStart_ = start_;
  rhs_[static_cast<std::size_t>(goal)] = 0.0;
  place(goal);
}

void IncrementalPlanner::updateVertex(int u) {
  const std::size_t us = static_cast<std::size_t>(u);
  if (u != goal_) {
    int next[4];
    const int n = neighbours(u, next);
    double best = kInfinity;
    for (int i = 0; i < n; ++i) {
      const std::size_t vs = static_cast<std::size_t>(next[i]);
      best = std::min(best, cost_[vs] + g_[vs]);
    }
    rhs_[us] = best;
  }
  requeue(u);
}

void IncrementalPlanner::requeue(int u) {
  const std::size_t us = static_cast<std::size_t>(u);
  if (g_[us] != rhs_[us]) {
    place(u);
  } else {
    remove(u);
  }
}

void IncrementalPlanner::computeShortestPath() {
  const std::size_t start = static_cast<std::size_t>(start_);
  while (!heap_.empty()) {
    const Key top = heap_.front();
    const Key startKey = keyOf(start_);
    const bool startConsistent = rhs_[start] == g_[start];
    // Cells whose key ties with the start's, up to rounding, are settled too, so that no cell the
    // path may enter is left inconsistent by a tie (D* Lite stops at the first key >= the
    // start's; zero-estimate cells, c = a exactly, make exact ties common). Settling more cells
    // in key order never harms.
    const double margin = 1e-9 * std::max(1.0, startKey.primary);
    if (top.primary > startKey.primary + margin && startConsistent) break;
    const int u = top.cell;
    const std::size_t us = static_cast<std::size_t>(u);
    const Key current = keyOf(u);
    if (keyLess(top.primary, top.secondary, current.primary, current.secondary)) {
      place(u);  // the start moved since it was queued: its key grew
      continue;
    }
    ++lastExpansions_;
    remove(u);
    int pred[4];
    const int n = neighbours(u, pred);
    if (g_[us] > rhs_[us]) {
      g_[us] = rhs_[us];
      // Cheaper through u: each neighbour p may now route into u.
      const double through = cost_[us] + g_[us];
      for (int i = 0; i < n; ++i) {
        const int p = pred[i];
        const std::size_t ps = static_cast<std::size_t>(p);
        if (p != goal_ && through < rhs_[ps]) {
          rhs_[ps] = through;
          requeue(p);
        }
      }
    } else {
      g_[us] = kInfinity;
      updateVertex(u);
      for (int i = 0; i < n; ++i) updateVertex(pred[i]);
    }
  }
}

PlanResult IncrementalPlanner::plan(const Cell& start, const Cell& goal) {
  if (!grid_.contains(start)) throw std::out_of_range("planner: start " + toString(start) + " is off the map");
  if (!grid_.contains(goal)) throw std::out_of_range("planner: goal " + toString(goal) + " is off the map");
  lastExpansions_ = 0;
  lastForwardExpansions_ = 0;
  start_ = grid_.index(start);
  const int target = grid_.index(goal);
  if (target != goal_) {
    restart(target);
    for (int v : changed_) changedFlag_[static_cast<std::size_t>(v)] = 0;
    changed_.clear();
  } else {
    kmCells_ += distance(lastStart_, start_);
    lastStart_ = start_;
    // A changed c(v) changes the edges into v: repair each neighbour's rhs.
    for (int v : changed_) {
      changedFlag_[static_cast<std::size_t>(v)] = 0;
      int pred[4];
      const int n = neighbours(v, pred);
      for (int i = 0; i < n; ++i) updateVertex(pred[i]);
    }
    changed_.clear();
  }
  computeShortestPath();
  PlanResult result;
  if (params_.ties == PlannerTies::CostToGo && descendPath(target, result)) return result;
  // The guided search's read-back rule needs every cell to cost more than 0 (a > 0): zero-cost
  // cells let PathPlanner take equal distances off its queue out of index order.
  if (params_.a > 0.0 && forwardPath(target, true, result)) return result;
  // a = 0, or (not expected: the tests never see it) a tie the guided search could not
  // resolve. The unguided search is PathPlanner's Dijkstra itself, step for step.
  if (!forwardPath(target, false, result)) throw std::logic_error("planner: no path read off a complete search");
  return result;
}

bool IncrementalPlanner::descendPath(int target, PlanResult& result) {
  result = PlanResult{};
  if (g_[static_cast<std::size_t>(start_)] == kInfinity) return false;
  // Every cell of an optimal path has a key no greater than the start's, so the backward search
  // left it consistent: g is exact along the way down. g falls strictly with every step when
  // every cell costs more than 0 (a > 0); a flat step (a = 0 and a zero estimate) or a dead end
  // hands over to the forward search.
  std::vector<int>& path = result.path;
  path.push_back(start_);
  double cost = 0.0;
  for (int v = start_; v != target;) {
    int next[4];
    const int n = neighbours(v, next);
    int chosen = -1;
    double least = kInfinity;
    for (int i = 0; i < n; ++i) {
      const std::size_t us = static_cast<std::size_t>(next[i]);
      const double toGo = cost_[us] + g_[us];
      if (toGo < least || (toGo == least && next[i] < chosen)) {
        least = toGo;
        chosen = next[i];
      }
    }
    if (chosen < 0 || least == kInfinity || !(g_[static_cast<std::size_t>(chosen)] < g_[static_cast<std::size_t>(v)])) {
      result = PlanResult{};
      return false;
    }
    cost += cost_[static_cast<std::size_t>(chosen)];  // summed from the start, as PathPlanner does
    path.push_back(chosen);
    v = chosen;
  }
  result.status = PlanStatus::Found;
  result.cost = cost;
  return true;
}

bool IncrementalPlanner::forwardPath(int target, bool guided, PlanResult& result) {
  result = PlanResult{};
  if (guided && g_[static_cast<std::size_t>(start_)] == kInfinity) return false;
  ++forwardStamp_;
  if (forwardStamp_ == 0) {  // wrapped: clear the stamps once
    std::fill(forwardSeen_.begin(), forwardSeen_.end(), 0u);
    forwardStamp_ = 1;
  }
  const auto seen = [this](int v) { return forwardSeen_[static_cast<std::size_t>(v)] == forwardStamp_; };
  // Lower bound on the cost from v to the goal: g(v) from the backward search (exact on every
  // cell within the margin of an optimal path), 0 for the unguided search.
  const auto bound = [&](int v) { return guided ? g_[static_cast<std::size_t>(v)] : 0.0; };
  forwardHeap_.clear();
  const auto later = [](const ForwardEntry& x, const ForwardEntry& y) {
    if (x.priority != y.priority) return x.priority > y.priority;
    return x.cell > y.cell;
  };
  forward_[static_cast<std::size_t>(start_)] = 0.0;
  forwardSeen_[static_cast<std::size_t>(start_)] = forwardStamp_;
  forwardHeap_.push_back(ForwardEntry{bound(start_), 0.0, start_});
  // Every cell whose distance from the start plus its bound is within `margin` of the best
  // cost is expanded, so every cell an equal-cost (in floating point) path may enter gets its
  // exact d(v). The margin dwarfs the rounding of g (relative 1e-16 per cell of a path) and is
  // below the backward search's settling margin (1e-9), so every cell it admits has an exact g.
  double best = kInfinity, margin = kInfinity;
  while (!forwardHeap_.empty()) {
    std::pop_heap(forwardHeap_.begin(), forwardHeap_.end(), later);
    const ForwardEntry top = forwardHeap_.back();
    forwardHeap_.pop_back();
    if (top.priority > best + margin) break;
    const std::size_t us = static_cast<std::size_t>(top.cell);
    if (top.distance > forward_[us]) continue;  // stale
    ++lastForwardExpansions_;
    if (top.cell == target) {
      best = top.distance;
      margin = guided ? 1e-10 * std::max(1.0, best) : 0.0;
      if (!guided) break;  // Dijkstra: the target's distance is final when it leaves the queue
      continue;
    }
    int next[4];
    const int n = neighbours(top.cell, next);
    for (int i = 0; i < n; ++i) {
      const int v = next[i];
      const std::size_t vs = static_cast<std::size_t>(v);
      // The very sum PathPlanner forms: d(u) + c(v), accumulated from the start.
      const double candidate = top.distance + cost_[vs];
      if (!seen(v) || candidate < forward_[vs]) {
        forwardSeen_[vs] = forwardStamp_;
        forward_[vs] = candidate;
        parent_[vs] = top.cell;
        const double h = bound(v);
        if (h != kInfinity) {
          forwardHeap_.push_back(ForwardEntry{candidate + h, candidate, v});
          std::push_heap(forwardHeap_.begin(), forwardHeap_.end(), later);
        }
      }
    }
  }
  if (best == kInfinity) return false;
  std::vector<int>& path = result.path;
  if (!guided) {
    // The unguided search made PathPlanner's very pushes and pops: its parents are PathPlanner's.
    for (int v = target; v != start_; v = parent_[static_cast<std::size_t>(v)]) path.push_back(v);
    path.push_back(start_);
    std::reverse(path.begin(), path.end());
    result.status = PlanStatus::Found;
    result.cost = best;
    return true;
  }
  // PathPlanner's predecessor of v: of the neighbours u with d(u) + c(v) == d(v), the first it
  // took off its queue, i.e. the least (d(u), u). Read back from the goal.
  path.push_back(target);
  for (int v = target; v != start_;) {
    const std::size_t vs = static_cast<std::size_t>(v);
    int prev[4];
    const int n = neighbours(v, prev);
    int chosen = -1;
    for (int i = 0; i < n; ++i) {
      const int u = prev[i];
      const std::size_t us = static_cast<std::size_t>(u);
      if (!seen(u) || forward_[us] + cost_[vs] != forward_[vs]) continue;
      if (chosen < 0 || forward_[us] < forward_[static_cast<std::size_t>(chosen)] ||
          (forward_[us] == forward_[static_cast<std::size_t>(chosen)] && u < chosen))
        chosen = u;
    }
    // Distances fall strictly towards the start (every cell costs at least a > 0).
    if (chosen < 0 || !(forward_[static_cast<std::size_t>(chosen)] < forward_[vs]) ||
        path.size() > static_cast<std::size_t>(grid_.cellCount()))
      return false;
    path.push_back(chosen);
    v = chosen;
  }
  std::reverse(path.begin(), path.end());
  result.status = PlanStatus::Found;
  result.cost = best;
  return true;
}

}  // namespace mapcomm
