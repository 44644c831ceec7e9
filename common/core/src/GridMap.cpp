#include "mapcomm/core/GridMap.hpp"

#include <cstdio>
#include <stdexcept>

namespace mapcomm {

std::string toString(const Cell& cell) {
  return "[" + std::to_string(cell.row) + ", " + std::to_string(cell.col) + "]";
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::vector<std::string> splitFields(const std::string& text, char separator) {
  std::vector<std::string> fields(1);
  for (char c : text) {
    if (c == separator) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

std::string escapeMarkup(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<int> windowCells(const GridShape& grid, const WindowShape& window, const Cell& centre) {
  std::vector<int> cells;
  cells.reserve(static_cast<std::size_t>(window.cellCount()));
  const int top = centre.row - window.rows / 2;
  const int left = centre.col - window.cols / 2;
  for (int r = top; r < top + window.rows; ++r) {
    if (r < 0 || r >= grid.rows) continue;
    for (int c = left; c < left + window.cols; ++c) {
      if (c < 0 || c >= grid.cols) continue;
      cells.push_back(r * grid.cols + c);
    }
  }
  return cells;
}

GridMap::GridMap(GridShape shape, std::vector<double> values) : shape_(shape), values_(std::move(values)) {
  if (shape_.rows <= 0 || shape_.cols <= 0)
    throw std::invalid_argument("map size must be positive, got " + std::to_string(shape_.rows) + " x " +
                                std::to_string(shape_.cols));
  if (values_.size() != static_cast<std::size_t>(shape_.cellCount()))
    throw std::invalid_argument("map has " + std::to_string(values_.size()) + " values, expected " +
                                std::to_string(shape_.cellCount()));
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!(values_[i] >= 0.0 && values_[i] <= 1.0))
      throw std::invalid_argument("map value at " + toString(shape_.cellAt(static_cast<int>(i))) +
                                  " is outside [0, 1]");
  }
}

}  // namespace mapcomm
