#pragma once
// What a run holds per map cell, whatever the measurements: the estimate of the memory a map
// needs, checked before a map is loaded (common/io, ScenarioLoader).
#include <cstdint>

#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/IncrementalPlanner.hpp"
#include "mapcomm/core/MapEstimator.hpp"

namespace mapcomm {

/// Bytes per map cell of one in-process run (both robots), by holder:
///   the map's values (8, double), its image while decoding (2, 16-bit), the Actor's decoder
///   and the Sensor's mirror (MapEstimator::bytesPerCell() each), the Actor's planner
///   (IncrementalPlanner::bytesPerCell()), the Sensor's sensed map (9: value and flag), its
///   count of the Actor's readings (8: two ints) and the final estimate written out (8).
/// A two-process run holds less in each process. Storage per touched cell comes on top.
constexpr int runBytesPerCell() {
  return 8 + 2 + 2 * MapEstimator::bytesPerCell() + IncrementalPlanner::bytesPerCell() + 9 + 8 + 8;
}

/// runBytesPerCell() times the map's cells, bytes.
inline std::uint64_t estimatedRunBytes(const GridShape& grid) {
  return static_cast<std::uint64_t>(grid.rows) * static_cast<std::uint64_t>(grid.cols) * runBytesPerCell();
}

}  // namespace mapcomm
