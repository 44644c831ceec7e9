#pragma once
// Folds the Sensor's per-step encoder timings (sensor_steps.csv) into the Actor's results
// (steps.csv and summary.json) of the same run folder, and redraws report.html's "Wire" section
// with the merged timings and both programs' wire counts (sensor_summary.json).
#include <string>

namespace mapcomm::tools {

/// Returns false (and changes nothing) if either side's steps or the Actor's summary are missing.
/// report.html is redrawn only if it exists and has the section.
bool mergeSensorResults(const std::string& folder);

}  // namespace mapcomm::tools
