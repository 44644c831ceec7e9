#include "mapcomm/core/PathWeights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mapcomm {
namespace {

// One-dimensional squared Euclidean distance transform (Felzenszwalb and Huttenlocher 2012):
// out[q] = min_p (q - p)^2 + f[p], exactly, in O(n). f uses `infinity` for "no site".
void distanceTransform1d(const std::vector<double>& f, std::vector<double>& out, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[static_cast<std::size_t>(q)] == inf) continue;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      const double s = ((f[static_cast<std::size_t>(q)] + q * 1.0 * q) - (f[static_cast<std::size_t>(p)] + p * 1.0 * p)) /
                       (2.0 * (q - p));
      if (s <= z[static_cast<std::size_t>(k)]) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    if (k == 0) {
      z[0] = -inf;
    } else {
      const int p = v[static_cast<std::size_t>(k - 1)];
      z[static_cast<std::size_t>(k)] = ((f[static_cast<std::size_t>(q)] + q * 1.0 * q) - (f[static_cast<std::size_t>(p)] + p * 1.0 * p)) /
                                        (2.0 * (q - p));
    }
    z[static_cast<std::size_t>(k) + 1] = inf;
  }
  if (k < 0) {
    std::fill(out.begin(), out.end(), inf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(j) + 1] < q) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    out[static_cast<std::size_t>(q)] = (q - p) * 1.0 * (q - p) + f[static_cast<std::size_t>(p)];
  }
}

}  // namespace

PathConverter::PathConverter(const GridShape& grid, double sigma) : grid_(grid) {
  if (!(sigma > 0.0)) throw std::invalid_argument("encoder.sigma must be positive");
  const long long maxSquared = static_cast<long long>(grid.rows - 1) * (grid.rows - 1) +
                               static_cast<long long>(grid.cols - 1) * (grid.cols - 1);
  table_.resize(static_cast<std::size_t>(maxSquared) + 1);
  const double scale = 1.0 / (2.0 * sigma * sigma);
  for (std::size_t d2 = 0; d2 < table_.size(); ++d2) table_[d2] = std::exp(-static_cast<double>(d2) * scale);
  const std::size_t n = static_cast<std::size_t>(grid.cellCount());
  squared_.resize(n);
  weights_.resize(n);
  const std::size_t longest = static_cast<std::size_t>(std::max(grid.rows, grid.cols));
  line_.resize(longest);
  lineOut_.resize(longest);
  sites_.resize(longest);
  breaks_.resize(longest + 1);
}

void PathConverter::transformLines(int lines, int length, int lineStride, int cellStride) {
  line_.resize(static_cast<std::size_t>(length));
  lineOut_.resize(static_cast<std::size_t>(length));
  for (int l = 0; l < lines; ++l) {
    const std::size_t first = static_cast<std::size_t>(l) * static_cast<std::size_t>(lineStride);
    for (int i = 0; i < length; ++i) line_[static_cast<std::size_t>(i)] = squared_[first + static_cast<std::size_t>(i * cellStride)];
    distanceTransform1d(line_, lineOut_, sites_, breaks_);
    for (int i = 0; i < length; ++i) squared_[first + static_cast<std::size_t>(i * cellStride)] = lineOut_[static_cast<std::size_t>(i)];
  }
}

const std::vector<double>& PathConverter::weights(const std::vector<int>& path) {
  if (path.empty()) {
    std::fill(weights_.begin(), weights_.end(), 0.0);
    return weights_;
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::fill(squared_.begin(), squared_.end(), inf);
  for (int cell : path) squared_[static_cast<std::size_t>(cell)] = 0.0;
  // The transform is separable: every column, then every row.
  transformLines(grid_.cols, grid_.rows, 1, grid_.cols);
  transformLines(grid_.rows, grid_.cols, grid_.cols, 1);
  // Squared distances between grid cells are integers, exact in double: look them up.
  for (std::size_t j = 0; j < weights_.size(); ++j) weights_[j] = table_[static_cast<std::size_t>(squared_[j])];
  return weights_;
}

std::vector<double> pathWeights(const GridShape& grid, const std::vector<int>& path, double sigma) {
  PathConverter converter(grid, sigma);
  return converter.weights(path);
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
