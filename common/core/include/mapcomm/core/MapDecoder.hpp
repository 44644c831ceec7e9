#pragma once
// What the Actor needs of a decoder: fuse readings, return the projected estimate. The exact
// Kalman decoder (MapEstimator) implements it; so does the predecessor's QP baseline
// (common/qp, optional, for noise-free timing comparisons).
#include <functional>
#include <memory>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

class MapDecoder {
 public:
  virtual ~MapDecoder() = default;
  /// `count` readings of one cell, each `value` with noise variance `variance` (> 0).
  virtual void addDirect(int cell, double value, double variance, int count = 1) = 0;
  /// One reading of the mean of `cells` (distinct) with noise variance `variance` (> 0).
  virtual void addAverage(const std::vector<int>& cells, double value, double variance) = 0;
  /// The estimate x_hat in [0, 1]^N (row-major).
  virtual std::vector<double> projectedMean() = 0;
};

/// Builds a decoder for a grid and a prior mean (prior variance 1).
using DecoderFactory = std::function<std::unique_ptr<MapDecoder>(const GridShape& grid, double priorMean)>;

/// The default: the exact Kalman decoder.
DecoderFactory kalmanDecoderFactory();

}  // namespace mapcomm
