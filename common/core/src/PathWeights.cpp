#include "mapcomm/core/PathWeights.hpp"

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

std::vector<double> pathWeights(const GridShape& grid, const std::vector<int>& path, double sigma) {
  if (!(sigma > 0.0)) throw std::invalid_argument("encoder.sigma must be positive");
  const std::size_t n = static_cast<std::size_t>(grid.cellCount());
  std::vector<double> weights(n, 0.0);
  if (path.empty()) return weights;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> squared(n, inf);
  for (int cell : path) squared[static_cast<std::size_t>(cell)] = 0.0;
  const int longest = std::max(grid.rows, grid.cols);
  std::vector<double> f(static_cast<std::size_t>(longest)), out(static_cast<std::size_t>(longest));
  std::vector<int> v(static_cast<std::size_t>(longest));
  std::vector<double> z(static_cast<std::size_t>(longest) + 1);
  // Columns first, then rows.
  f.resize(static_cast<std::size_t>(grid.rows));
  out.resize(static_cast<std::size_t>(grid.rows));
  for (int c = 0; c < grid.cols; ++c) {
    for (int r = 0; r < grid.rows; ++r) f[static_cast<std::size_t>(r)] = squared[static_cast<std::size_t>(r * grid.cols + c)];
    distanceTransform1d(f, out, v, z);
    for (int r = 0; r < grid.rows; ++r) squared[static_cast<std::size_t>(r * grid.cols + c)] = out[static_cast<std::size_t>(r)];
  }
  f.resize(static_cast<std::size_t>(grid.cols));
  out.resize(static_cast<std::size_t>(grid.cols));
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) f[static_cast<std::size_t>(c)] = squared[static_cast<std::size_t>(r * grid.cols + c)];
    distanceTransform1d(f, out, v, z);
    for (int c = 0; c < grid.cols; ++c) squared[static_cast<std::size_t>(r * grid.cols + c)] = out[static_cast<std::size_t>(c)];
  }
  const double scale = 1.0 / (2.0 * sigma * sigma);
  for (std::size_t j = 0; j < n; ++j) weights[j] = std::exp(-squared[j] * scale);
  return weights;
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
