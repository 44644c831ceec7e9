#include "mapcomm/core/Abstraction.hpp"

namespace mapcomm {

std::vector<AbstractionRow> abstractionRows(const GridShape& grid, const Codebook& codebook, int theta,
                                            const Cell& centre) {
  const WindowShape& window = codebook.window();
  const int top = centre.row - window.rows / 2;
  const int left = centre.col - window.cols / 2;
  std::vector<AbstractionRow> rows;
  for (const std::vector<int>& group : codebook.at(theta).groups) {
    AbstractionRow row;
    for (int offset : group) {
      const Cell cell{top + offset / window.cols, left + offset % window.cols};
      if (grid.contains(cell)) row.cells.push_back(grid.index(cell));
    }
    if (!row.cells.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<double> applyRows(const std::vector<AbstractionRow>& rows, const std::vector<double>& x) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const AbstractionRow& row : rows) {
    double sum = 0.0;
    for (int j : row.cells) sum += x[static_cast<std::size_t>(j)];
    out.push_back(sum / static_cast<double>(row.cells.size()));
  }
  return out;
}

}  // namespace mapcomm
