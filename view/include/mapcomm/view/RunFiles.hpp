#pragma once
// All the files of one run in its output folder: io's text files (steps.csv, estimate.csv,
// summary.json, run.json) and the view's picture and page (final_map.png, report.html).
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/io/Results.hpp"
#include "mapcomm/view/RunPicture.hpp"

namespace mapcomm::view {

/// Creates `folder` if needed and writes summary.json, steps.csv, estimate.csv, final_map.png,
/// report.html and (when output.source.loaded is set) run.json. Consumes `output` (its final
/// estimate moves into the picture). Throws std::runtime_error naming the file that could not be
/// written.
void writeRunOutput(const std::string& folder, const GridShape& grid, io::RunOutput&& output);

/// final_map.png: `estimate` (the run's final one) with every layer of drawRunPicture.
RgbImage finalRunPicture(const GridShape& grid, const io::RunOutput& output, std::vector<double> estimate);

}  // namespace mapcomm::view
