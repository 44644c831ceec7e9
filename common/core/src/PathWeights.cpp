#include "mapcomm/core/PathWeights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace mapcomm {

PathConverter::PathConverter(const GridShape& grid, double sigma) : grid_(grid) {
  if (!(sigma > 0.0)) throw std::invalid_argument("encoder.sigma must be positive");
  scale_ = 1.0 / (2.0 * sigma * sigma);
}

void PathConverter::setPath(const std::vector<int>& path) {
  rowStart_.clear();
  columns_.clear();
  if (path.empty()) return;
  std::vector<std::pair<int, int>> cells;  // (row, col)
  cells.reserve(path.size());
  for (int cell : path) cells.emplace_back(cell / grid_.cols, cell % grid_.cols);
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  firstRow_ = cells.front().first;
  const int rows = cells.back().first - firstRow_ + 1;
  rowStart_.assign(static_cast<std::size_t>(rows) + 1, 0);
  for (const auto& [row, col] : cells) ++rowStart_[static_cast<std::size_t>(row - firstRow_) + 1];
  for (std::size_t r = 1; r < rowStart_.size(); ++r) rowStart_[r] += rowStart_[r - 1];
  for (const auto& cell : cells) columns_.push_back(cell.second);
}

double PathConverter::weight(int cell) const {
  if (columns_.empty()) return 0.0;
  const int row = cell / grid_.cols, col = cell % grid_.cols;
  const int rows = static_cast<int>(rowStart_.size()) - 1;
  long long best = std::numeric_limits<long long>::max();
  // Rows at distance dr above and below; stop once dr^2 alone is no better than the best.
  for (int dr = 0;; ++dr) {
    const long long rowPart = static_cast<long long>(dr) * dr;
    if (rowPart >= best) break;
    const int candidates[2] = {row - dr - firstRow_, row + dr - firstRow_};
    const bool above = candidates[0] >= 0 && candidates[0] < rows, below = dr > 0 && candidates[1] >= 0 && candidates[1] < rows;
    if (candidates[0] < 0 && candidates[1] >= rows) break;  // both sides beyond the path's rows
    for (int side = 0; side < 2; ++side) {
      if (side == 0 ? !above : !below) continue;
      const auto first = columns_.begin() + rowStart_[static_cast<std::size_t>(candidates[side])];
      const auto last = columns_.begin() + rowStart_[static_cast<std::size_t>(candidates[side]) + 1];
      const auto at = std::lower_bound(first, last, col);  // nearest columns: *at and the one before
      if (at != last) best = std::min(best, rowPart + static_cast<long long>(*at - col) * (*at - col));
      if (at != first) best = std::min(best, rowPart + static_cast<long long>(col - *(at - 1)) * (col - *(at - 1)));
    }
  }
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
