#pragma once
// The Sensor's path converter (the paper's equation 9).
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// w(p) = max over path cells p* of exp(-||p - p*||^2 / (2 sigma^2)), distances in cells,
/// evaluated only at the cells asked for (the encoder reads the Sensor's window and the cells it
/// has sensed), never over the whole map. For one path (set once per step) a weight is a scan of
/// the path that skips what cannot be nearer: consecutive path cells are at most `step` apart
/// (1 for the Actor's 4-connected plans), so a cell at distance d from path cell i is at least
/// d - step * |j - i| from path cell j. Holds O(|path|) memory, nothing per map cell.
///
/// The value is exp(-d2 * (1 / (2 sigma^2))) with d2 the exact integer squared distance to the
/// nearest path cell: bit for bit the value the previous whole-map distance transform gave.
class PathConverter {
 public:
  /// Precondition: sigma > 0 (std::invalid_argument otherwise).
  PathConverter(const GridShape& grid, double sigma);
  /// The path (linear indices on the map, any order, repeats allowed) for the next weight() calls.
  void setPath(const std::vector<int>& path);
  /// w(cell) for the current path; 0 if the path is empty. Precondition: cell on the map.
  double weight(int cell) const;

 private:
  GridShape grid_;
  double scale_;               // 1 / (2 sigma^2), per squared cell
  std::vector<int> rows_, cols_;  // the path's cells, in path order
  double step_ = 1.0;          // largest distance between consecutive path cells, cells (>= 1)
  mutable std::size_t hint_ = 0;  // path index nearest to the last cell asked for (a search start)
};

/// The same function by the direct formula, O(N * |path|) over the whole map: the reference
/// used by the tests.
std::vector<double> pathWeightsDirect(const GridShape& grid, const std::vector<int>& path, double sigma);

}  // namespace mapcomm
