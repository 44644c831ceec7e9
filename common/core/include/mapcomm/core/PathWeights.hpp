#pragma once
// The Sensor's path converter (the paper's equation 9).
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// w(p) = max over path cells p* of exp(-||p - p*||^2 / (2 sigma^2)), distances in cells.
/// Computed as the Gaussian of the exact squared Euclidean distance to the nearest path cell
/// (a separable distance transform, O(N)). An empty path gives all-zero weights.
/// Precondition: sigma > 0.
std::vector<double> pathWeights(const GridShape& grid, const std::vector<int>& path, double sigma);

/// The same function, for repeated use on one grid (the Sensor, every step): keeps its buffers
/// and a table of exp(-d^2 / (2 sigma^2)) over the integer squared distances d^2 the grid has,
/// so that a step allocates nothing and evaluates no exponential.
class PathConverter {
 public:
  /// Precondition: sigma > 0 (std::invalid_argument otherwise).
  PathConverter(const GridShape& grid, double sigma);
  /// Weights for `path` (linear indices); valid until the next call.
  const std::vector<double>& weights(const std::vector<int>& path);

 private:
  /// 1-D squared distance transform of `lines` lines of `length` cells each, in place in
  /// squared_; line l starts at cell l * lineStride, its cells are cellStride apart.
  void transformLines(int lines, int length, int lineStride, int cellStride);

  GridShape grid_;
  std::vector<double> table_;    // by squared distance
  std::vector<double> squared_;  // per cell
  std::vector<double> weights_;  // per cell
  std::vector<double> line_, lineOut_, breaks_;
  std::vector<int> sites_;
};

/// The same function by the direct formula, O(N * |path|): the reference used by the tests.
std::vector<double> pathWeightsDirect(const GridShape& grid, const std::vector<int>& path, double sigma);

}  // namespace mapcomm
