#include "mapcomm/core/PathWeights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mapcomm {

PathConverter::PathConverter(const GridShape& grid, double sigma) : grid_(grid) {
  if (!(sigma > 0.0)) throw std::invalid_argument("encoder.sigma must be positive");
  scale_ = 1.0 / (2.0 * sigma * sigma);
}

void PathConverter::setPath(const std::vector<int>& path) {
  rows_.resize(path.size());
  cols_.resize(path.size());
  step_ = 1.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    rows_[i] = path[i] / grid_.cols;
    cols_[i] = path[i] % grid_.cols;
    if (i > 0) {
      const double dr = rows_[i] - rows_[i - 1], dc = cols_[i] - cols_[i - 1];
      step_ = std::max(step_, std::sqrt(dr * dr + dc * dc));
    }
  }
}

double PathConverter::weight(int cell) const {
  if (rows_.empty()) return 0.0;
  const long long row = cell / grid_.cols, col = cell % grid_.cols;
  auto squaredDistance = [&](std::size_t i) {
    const long long dr = rows_[i] - row, dc = cols_[i] - col;
    return dr * dr + dc * dc;
  };
  // Start from the path cell nearest to the previous query (queries come in runs of
  // neighbouring cells), so that the bound below prunes from the first step.
  std::size_t nearest = std::min(hint_, rows_.size() - 1);
  long long best = squaredDistance(nearest);
  double bestDistance = std::sqrt(static_cast<double>(best));
  for (std::size_t i = 0; i < rows_.size();) {
    const long long d2 = squaredDistance(i);
    const double d = std::sqrt(static_cast<double>(d2));
    if (d2 < best) {
      best = d2;
      bestDistance = d;
      nearest = i;
    }
    // Path cells i + 1 .. i + k with k * step <= d - bestDistance are no nearer than the best:
    // skip to i + k (the margin covers the rounding of the square roots).
    const double k = (d - bestDistance) / step_ - 1e-9;
    i += k >= 2.0 ? static_cast<std::size_t>(k) : 1;
  }
  hint_ = nearest;
  return std::exp(-static_cast<double>(best) * scale_);
}

std::vector<double> pathWeightsDirect(const GridShape& grid, const std::vector<int>& path, double sigma) {
  if (!(sigma > 0.0)) throw std::invalid_argument("encoder.sigma must be positive");
  std::vector<double> weights(static_cast<std::size_t>(grid.cellCount()), 0.0);
  for (int j = 0; j < grid.cellCount(); ++j) {
    const Cell p = grid.cellAt(j);
    double best = 0.0;
    for (int cell : path) {
      const Cell q = grid.cellAt(cell);
      const double d2 = double(p.row - q.row) * (p.row - q.row) + double(p.col - q.col) * (p.col - q.col);
      best = std::max(best, std::exp(-d2 / (2.0 * sigma * sigma)));
    }
    weights[static_cast<std::size_t>(j)] = best;
  }
  return weights;
}

}  // namespace mapcomm
