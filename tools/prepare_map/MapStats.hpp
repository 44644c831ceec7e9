#pragma once
// mapcomm-prepare-map --stats: the statistics of a map file that decide whether a map suits the
// planner's thresholds.
#include <string>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::prepare_map {

/// Size of the largest 4-connected set of cells whose value is <= threshold.
int largestRegion(const GridMap& map, double threshold);

/// The report of `--stats` for map file `file`: size, cells, the fractions of cells <= 0.201 and
/// <= 0.501, mean, min, max and the largest 4-connected region under each threshold (4 decimals).
/// Throws std::runtime_error naming the file if it cannot be loaded.
std::string mapStatistics(const std::string& file);

}  // namespace mapcomm::prepare_map
