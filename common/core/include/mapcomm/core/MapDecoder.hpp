#pragma once
// What the Actor needs of a decoder: fuse readings, then read the projected estimate cell by
// cell and learn which cells changed. The exact Kalman decoder (MapEstimator) implements it;
// so does the predecessor's QP baseline (common/qp, optional, for noise-free timing comparisons).
//
// A step's use: addDirect / addAverage for the step's readings, then update() once, then
// projectedMeanAt() for the cells update() returned (the planner's repair). Nothing here is
// proportional to the map's size except projectedMean(), which is for output files.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// The Actor's decoder (scenario key `decoder`): Kalman ("kalman": MapEstimator, M's envelope
/// LDL^T updated incrementally), KalmanSparse ("kalman-sparse": the same decoder, M refactorised
/// with a fill-reducing ordering at every change; rounding differs) or Qp ("qp": the
/// predecessor's decoder, noise-free only). The Sensor's mirror is always a Kalman one.
enum class DecoderKind { Kalman, KalmanSparse, Qp };
/// "kalman", "kalman-sparse", "qp" (exactly); std::invalid_argument naming the allowed names.
DecoderKind parseDecoderKind(const std::string& text);
std::string toString(DecoderKind decoder);  // the scenario key's value

class MapDecoder {
 public:
  virtual ~MapDecoder() = default;
  /// `count` readings of one cell, each `value` with noise variance `variance` (> 0).
  virtual void addDirect(int cell, double value, double variance, int count = 1) = 0;
  /// One reading of the mean of `cells` (distinct) with noise variance `variance` (> 0).
  virtual void addAverage(const std::vector<int>& cells, double value, double variance) = 0;
  /// Brings the estimate up to date with every reading so far. Returns the cells (linear
  /// indices, each once, in no particular order) whose projected estimate differs from its
  /// value at the previous call (the first call: from the prior mean, projected). Valid until
  /// the next call.
  virtual const std::vector<int>& update() = 0;
  /// The estimate x_hat at `cell`, in [0, 1], as of the last update(). Precondition: on the map.
  virtual double projectedMeanAt(int cell) const = 0;
  /// N, the number of cells of the decoder's grid.
  virtual int cellCount() const = 0;

  /// The whole estimate x_hat in [0, 1]^N (row-major), after update(). O(N): for outputs
  /// only. It calls update(), so a caller that tracks changes must have read the previous
  /// update()'s list first (ActorAgent does in endStep: after endStep it is safe, as the live
  /// view and the replay do).
  std::vector<double> projectedMean();
};

/// Builds a decoder for a grid and a prior mean (prior variance 1).
using DecoderFactory = std::function<std::unique_ptr<MapDecoder>(const GridShape& grid, double priorMean)>;

}  // namespace mapcomm
