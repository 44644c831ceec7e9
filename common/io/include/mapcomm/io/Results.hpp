#pragma once
// Result files of one run, written into an output folder (each file atomically).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mapcomm/core/Agents.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/RunSummary.hpp"

namespace mapcomm::io {

struct RunOutput {
  RunSummary summary;
  std::string scenarioName;
  std::vector<StepRecord> steps;
  std::vector<double> finalEstimate;  // projected, row-major
  std::vector<int> actorTraversed;    // linear indices of the cells the Actor entered
  std::vector<Cell> sensorPositions;  // positions of the abstractions the Actor applied
  std::optional<std::uint32_t> sensorSeed;  // the paired Sensor's seed (DDS runs)
};

/// Creates `folder` if needed and writes summary.json, steps.csv, estimate.csv and final_map.png.
/// Throws std::runtime_error naming the file that could not be written.
void writeRunOutput(const std::string& folder, const GridShape& grid, const RunOutput& output);

/// summary.json only (for a partial run that must still leave a summary).
std::string summaryJson(const RunOutput& output);

/// Renders an estimate (values in [0, 1], dark = easy) with the Actor's cells blue and the
/// Sensor's positions red, scaled up to at least 512 pixels. Writes a PNG.
void writeMapPicture(const std::string& path, const GridShape& grid, const std::vector<double>& values,
                     const std::vector<int>& actorCells, const std::vector<Cell>& sensorCells);

/// Writes `text` to `path` through a temporary file and a rename.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace mapcomm::io
