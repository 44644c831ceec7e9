#include "MapStats.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <vector>

#include "mapcomm/io/MapImage.hpp"

namespace mapcomm::prepare_map {

int largestRegion(const GridMap& map, double threshold) {
  const auto& shape = map.shape();
  std::vector<char> seen(static_cast<std::size_t>(shape.cellCount()), 0);
  std::vector<int> stack;
  int best = 0;
  for (int start = 0; start < shape.cellCount(); ++start) {
    if (seen[start] || map.at(start) > threshold) continue;
    int size = 0;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      ++size;
      const Cell p = shape.cellAt(cell);
      const Cell next[4] = {{p.row - 1, p.col}, {p.row + 1, p.col}, {p.row, p.col - 1}, {p.row, p.col + 1}};
      for (const auto& n : next) {
        if (!shape.contains(n)) continue;
        const int k = shape.index(n);
        if (seen[k] || map.at(k) > threshold) continue;
        seen[k] = 1;
        stack.push_back(k);
      }
    }
    best = std::max(best, size);
  }
  return best;
}

std::string mapStatistics(const std::string& file) {
  const GridMap map = io::loadMapImage(file);  // throws with the file name
  const auto& values = map.values();
  const double cells = static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  auto fraction = [&](double t) {
    return static_cast<double>(std::count_if(values.begin(), values.end(), [t](double v) { return v <= t; })) / cells;
  };
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  std::ostringstream out;
  out << std::fixed << std::setprecision(4);
  out << "map: " << file << "\n"
      << "size: " << map.shape().cols << " x " << map.shape().rows << " (cols x rows)\n"
      << "cells: " << values.size() << "\n"
      << "fraction <= 0.201: " << fraction(0.201) << "\n"
      << "fraction <= 0.501: " << fraction(0.501) << "\n"
      << "mean: " << sum / cells << "\n"
      << "min: " << *lo << "\n"
      << "max: " << *hi << "\n"
      << "largest 4-connected region <= 0.201: " << largestRegion(map, 0.201) / cells << " of the cells\n"
      << "largest 4-connected region <= 0.501: " << largestRegion(map, 0.501) / cells << " of the cells\n";
  return out.str();
}

}  // namespace mapcomm::prepare_map
