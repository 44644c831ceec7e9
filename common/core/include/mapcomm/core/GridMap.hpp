#pragma once
// Grid geometry and cell values shared by every component.
//
// Position convention (used by every configuration file, message and output):
//   a position is written [row, col], both 0-based; row 0 is the top row of the map image,
//   col 0 its left column. The linear cell index is row * cols + col (row-major).
#include <cstddef>
#include <string>
#include <vector>

namespace mapcomm {

/// A cell position, [row, col], 0-based (see the convention above).
struct Cell {
  int row = 0;
  int col = 0;
  bool operator==(const Cell& other) const { return row == other.row && col == other.col; }
  bool operator!=(const Cell& other) const { return !(*this == other); }
};

std::string toString(const Cell& cell);  // "[row, col]"
/// A number in messages, printf's %g: 6 significant digits, so -1e-09 stays -1e-09.
std::string formatNumber(double value);
/// The fields of `text` between the separators: n separators give n + 1 fields, so "a,,b," is
/// "a", "", "b", "" and "" is one empty field (a CSV line, a dotted key, a list argument).
std::vector<std::string> splitFields(const std::string& text, char separator);
/// `text` with & < > " ' replaced by their XML / HTML entities, for element text and quoted
/// attribute values (the run report's HTML and SVG, the static discovery document).
std::string escapeMarkup(const std::string& text);

/// Map size and index arithmetic. Cheap to copy.
struct GridShape {
  int rows = 0;
  int cols = 0;
  int cellCount() const { return rows * cols; }
  bool contains(const Cell& cell) const {
    return cell.row >= 0 && cell.row < rows && cell.col >= 0 && cell.col < cols;
  }
  int index(const Cell& cell) const { return cell.row * cols + cell.col; }
  Cell cellAt(int index) const { return Cell{index / cols, index % cols}; }
  bool operator==(const GridShape& o) const { return rows == o.rows && cols == o.cols; }
};

/// A square or rectangular window centred on a cell: rows x cols cells, odd sizes only, so the
/// centre cell is at offset (rows / 2, cols / 2).
struct WindowShape {
  int rows = 0;
  int cols = 0;
  int cellCount() const { return rows * cols; }
};

/// Linear indices of the in-map cells of a window centred at `centre`, row-major over the window.
/// Cells off the map are dropped (clipping at the map edge).
std::vector<int> windowCells(const GridShape& grid, const WindowShape& window, const Cell& centre);

/// A map of traversal difficulty, values in [0, 1] (1 = not traversable), row-major.
class GridMap {
 public:
  GridMap() = default;
  /// Throws std::invalid_argument if the size does not match or a value is outside [0, 1].
  GridMap(GridShape shape, std::vector<double> values);

  const GridShape& shape() const { return shape_; }
  double at(const Cell& cell) const { return values_[shape_.index(cell)]; }
  double at(int index) const { return values_[index]; }
  const std::vector<double>& values() const { return values_; }

 private:
  GridShape shape_;
  std::vector<double> values_;
};

}  // namespace mapcomm
