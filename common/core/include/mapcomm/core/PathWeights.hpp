#pragma once
// The Sensor's path converter (the paper's equation 9).
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// w(p) = max over path cells p* of exp(-||p - p*||^2 / (2 sigma^2)), distances in cells,
/// evaluated only at the cells asked for (the encoder reads the Sensor's window and the cells it
/// has sensed), never over the whole map. For one path (set once per step) a weight costs a
/// search of the path's rows outwards from the cell's row, stopping once the row distance alone
/// exceeds the best distance found: O(r log |path|) for r rows searched. Holds O(|path|) memory,
/// nothing per map cell.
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
  double scale_;                // 1 / (2 sigma^2), per squared cell
  int firstRow_ = 0;            // rows of the path's bounding box
  std::vector<int> rowStart_;   // per row from firstRow_: offset into columns_; one extra at the end
  std::vector<int> columns_;    // the path's columns, row by row, ascending within a row
};

/// The same function by the direct formula, O(N * |path|) over the whole map: the reference
/// used by the tests.
std::vector<double> pathWeightsDirect(const GridShape& grid, const std::vector<int>& path, double sigma);

}  // namespace mapcomm
