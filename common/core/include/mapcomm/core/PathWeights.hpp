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

/// The same function by the direct formula, O(N * |path|): the reference used by the tests.
std::vector<double> pathWeightsDirect(const GridShape& grid, const std::vector<int>& path, double sigma);

}  // namespace mapcomm
