#include "Inclination.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace mapcomm::prepare_map {

namespace {

std::string describe(const PixelWindow& w) {
  return std::to_string(w.col) + "," + std::to_string(w.row) + "," + std::to_string(w.width) + "," +
         std::to_string(w.height);
}

bool inside(const PixelWindow& outer, const PixelWindow& inner) {
  return inner.col >= outer.col && inner.row >= outer.row && inner.width >= 0 && inner.height >= 0 &&
         inner.col + inner.width <= outer.col + outer.width && inner.row + inner.height <= outer.row + outer.height;
}

// Tolerance for lattice-cell edges computed in floating point (in DEM pixels).
constexpr double kEdgeTolerance = 1e-9;

}  // namespace

Grid neighbourDifferenceSums(const Grid& elevation) {
  return neighbourDifferenceSums(elevation, {}, PixelWindow{0, 0, elevation.cols, elevation.rows});
}

Grid neighbourDifferenceSums(const Grid& elevation, const std::vector<bool>& usable, const PixelWindow& region) {
  const std::size_t count = static_cast<std::size_t>(elevation.rows) * static_cast<std::size_t>(elevation.cols);
  if (elevation.rows < 0 || elevation.cols < 0 || elevation.values.size() != count)
    throw std::invalid_argument("elevation grid: " + std::to_string(elevation.values.size()) +
                                " values for " + std::to_string(elevation.rows) + " x " +
                                std::to_string(elevation.cols) + " cells");
  if (!usable.empty() && usable.size() != count)
    throw std::invalid_argument("elevation grid: usable mask has the wrong size");
  if (!inside(PixelWindow{0, 0, elevation.cols, elevation.rows}, region))
    throw std::invalid_argument("region " + describe(region) + " is not inside the " +
                                std::to_string(elevation.cols) + " x " + std::to_string(elevation.rows) + " grid");
  auto isUsable = [&](int r, int c) {
    return usable.empty() || usable[static_cast<std::size_t>(r) * elevation.cols + c];
  };

  Grid z{region.height, region.width, std::vector<double>(static_cast<std::size_t>(region.height) * region.width, 0.0)};
  for (int r = region.row; r < region.row + region.height; ++r) {
    for (int c = region.col; c < region.col + region.width; ++c) {
      if (!isUsable(r, c))
        throw std::invalid_argument("cell [" + std::to_string(r) + ", " + std::to_string(c) +
                                    "] of the region has no elevation");
      const double y = elevation.at(r, c);
      double sum = 0.0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (dr == 0 && dc == 0) continue;
          const int nr = r + dr;
          const int nc = c + dc;
          if (nr < 0 || nr >= elevation.rows || nc < 0 || nc >= elevation.cols || !isUsable(nr, nc)) continue;
          sum += std::abs(y - elevation.at(nr, nc));
        }
      }
      z.values[static_cast<std::size_t>(r - region.row) * region.width + (c - region.col)] = sum;
    }
  }
  return z;
}

Normalised normalise(const Grid& z) {
  if (z.values.empty()) throw std::invalid_argument("cannot normalise an empty map");
  const auto [lo, hi] = std::minmax_element(z.values.begin(), z.values.end());
  Normalised result{Grid{z.rows, z.cols, std::vector<double>(z.values.size())}, *lo, *hi};
  const double range = result.maxZ - result.minZ;
  if (!(range > 0.0)) {
    std::ostringstream message;
    message.precision(17);
    message << "the terrain is flat: max z = min z = " << result.minZ
            << ", so x = (z - min z) / (max z - min z) is undefined";
    throw FlatTerrainError(result.minZ, message.str());
  }
  for (std::size_t i = 0; i < z.values.size(); ++i)
    result.map.values[i] = std::clamp((z.values[i] - result.minZ) / range, 0.0, 1.0);
  return result;
}

PixelWindow requiredRegion(int demWidth, int demHeight, const PixelWindow& window, int cols, int rows) {
  if (cols <= 0 || rows <= 0) throw std::invalid_argument("map size must be positive");
  if (window.width <= 0 || window.height <= 0 || !inside(PixelWindow{0, 0, demWidth, demHeight}, window))
    throw std::invalid_argument("window " + describe(window) + " is not inside the DEM");
  const double cellWidth = static_cast<double>(window.width) / cols;
  const double cellHeight = static_cast<double>(window.height) / rows;
  const int left = std::max(0, static_cast<int>(std::floor(window.col - cellWidth + kEdgeTolerance)));
  const int top = std::max(0, static_cast<int>(std::floor(window.row - cellHeight + kEdgeTolerance)));
  const int right =
      std::min(demWidth, static_cast<int>(std::ceil(window.col + window.width + cellWidth - kEdgeTolerance)));
  const int bottom =
      std::min(demHeight, static_cast<int>(std::ceil(window.row + window.height + cellHeight - kEdgeTolerance)));
  return PixelWindow{left, top, right - left, bottom - top};
}

Lattice areaAverage(const DemPatch& patch, const PixelWindow& window, int cols, int rows) {
  if (cols <= 0 || rows <= 0) throw std::invalid_argument("map size must be positive");
  if (cols > window.width || rows > window.height)
    throw std::invalid_argument("map size " + std::to_string(cols) + "x" + std::to_string(rows) +
                                " exceeds the window " + describe(window) +
                                " (area averaging only reduces resolution)");
  const std::size_t patchCount = static_cast<std::size_t>(patch.region.width) * patch.region.height;
  if (patch.elevation.size() != patchCount || (!patch.valid.empty() && patch.valid.size() != patchCount))
    throw std::invalid_argument("DEM patch: data size does not match its region");
  if (!inside(PixelWindow{0, 0, patch.demWidth, patch.demHeight}, patch.region))
    throw std::invalid_argument("DEM patch region " + describe(patch.region) + " is not inside the DEM");
  if (!inside(patch.region, window))
    throw std::invalid_argument("window " + describe(window) + " is not inside the DEM patch " +
                                describe(patch.region));

  Lattice lattice{Grid{rows + 2, cols + 2, std::vector<double>(static_cast<std::size_t>(rows + 2) * (cols + 2), 0.0)},
                  std::vector<bool>(static_cast<std::size_t>(rows + 2) * (cols + 2), false)};

  // Edges of lattice cell k (k = -1 .. n) along one axis, in DEM pixels. Computed from integers
  // (k * size / n) so that the edges of the window itself are exact.
  auto edge = [](int origin, int size, int n, int k) {
    return origin + static_cast<double>(k) * size / n;
  };
  for (int i = -1; i <= rows; ++i) {
    const double y0 = edge(window.row, window.height, rows, i);
    const double y1 = edge(window.row, window.height, rows, i + 1);
    if (y0 < patch.region.row - kEdgeTolerance || y1 > patch.region.row + patch.region.height + kEdgeTolerance) continue;
    const int py0 = std::max(patch.region.row, static_cast<int>(std::floor(y0 + kEdgeTolerance)));
    const int py1 = std::min(patch.region.row + patch.region.height, static_cast<int>(std::ceil(y1 - kEdgeTolerance)));
    for (int j = -1; j <= cols; ++j) {
      const double x0 = edge(window.col, window.width, cols, j);
      const double x1 = edge(window.col, window.width, cols, j + 1);
      if (x0 < patch.region.col - kEdgeTolerance || x1 > patch.region.col + patch.region.width + kEdgeTolerance)
        continue;
      const int px0 = std::max(patch.region.col, static_cast<int>(std::floor(x0 + kEdgeTolerance)));
      const int px1 = std::min(patch.region.col + patch.region.width, static_cast<int>(std::ceil(x1 - kEdgeTolerance)));
      double weighted = 0.0;
      double area = 0.0;
      bool ok = true;
      for (int py = py0; py < py1 && ok; ++py) {
        const double wy = std::min(y1, py + 1.0) - std::max(y0, static_cast<double>(py));
        if (wy <= kEdgeTolerance) continue;
        for (int px = px0; px < px1; ++px) {
          const double wx = std::min(x1, px + 1.0) - std::max(x0, static_cast<double>(px));
          if (wx <= kEdgeTolerance) continue;
          const std::size_t k = static_cast<std::size_t>(py - patch.region.row) * patch.region.width +
                                static_cast<std::size_t>(px - patch.region.col);
          if (!patch.valid.empty() && !patch.valid[k]) {
            ok = false;
            break;
          }
          weighted += wx * wy * patch.elevation[k];
          area += wx * wy;
        }
      }
      if (!ok || !(area > 0.0)) continue;
      const std::size_t cell = static_cast<std::size_t>(i + 1) * (cols + 2) + static_cast<std::size_t>(j + 1);
      lattice.elevation.values[cell] = weighted / area;
      lattice.usable[cell] = true;
    }
  }
  return lattice;
}

Normalised inclinationMap(const DemPatch& patch, const PixelWindow& window, int cols, int rows) {
  const Lattice lattice = areaAverage(patch, window, cols, rows);
  for (int r = 1; r <= rows; ++r)
    for (int c = 1; c <= cols; ++c)
      if (!lattice.usable[static_cast<std::size_t>(r) * (cols + 2) + c])
        throw std::invalid_argument("map cell [" + std::to_string(r - 1) + ", " + std::to_string(c - 1) +
                                    "] covers nodata pixels of the DEM");
  const Grid z = neighbourDifferenceSums(lattice.elevation, lattice.usable, PixelWindow{1, 1, cols, rows});
  return normalise(z);
}

}  // namespace mapcomm::prepare_map
