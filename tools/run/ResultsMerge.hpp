#pragma once
// Folds the Sensor's per-step encoder timings (sensor_steps.csv) into the Actor's results
// (steps.csv and summary.json) of the same run folder.
#include <string>

namespace mapcomm::tools {

/// Returns false (and changes nothing) if either side's files are missing.
bool mergeSensorTimings(const std::string& folder);

}  // namespace mapcomm::tools
