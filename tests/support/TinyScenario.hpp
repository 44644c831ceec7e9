#pragma once
// A small scenario written into a temporary folder: a ridge world with a gap, the 15 x 15
// codebook, and a lawnmower path over the middle. Used by the loader, loop and system tests.
#include <filesystem>
#include <fstream>
#include <string>

#include "TestWorlds.hpp"
#include "mapcomm/io/MapImage.hpp"

namespace mapcomm::testing {

/// Writes map.png and scenario.yaml into `folder`; returns the scenario path. `extra` lines
/// are appended to the YAML (top-level keys) to vary it.
inline std::string writeTinyScenario(const std::filesystem::path& folder, const std::string& extra = "") {
  std::filesystem::create_directories(folder);
  const int rows = 40, cols = 48;
  std::vector<double> values(static_cast<std::size_t>(rows * cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      double v = 0.05 + 0.1 * ((r * 7 + c * 3) % 5) / 5.0;
      if (c >= 20 && c <= 23 && r >= 6) v = 0.9;   // a wall with a gap at the top
      if (r >= 28 && c >= 30 && c <= 40) v = 0.7;  // a block near the goal
      values[static_cast<std::size_t>(r * cols + c)] = v;
    }
  io::saveMapImage((folder / "map.png").string(), GridMap(GridShape{rows, cols}, values));
  std::ofstream out(folder / "scenario.yaml");
  out << "name: tiny\n"
      << "map: {file: map.png}\n"
      << "templates: " << MAPCOMM_SOURCE_DIR << "/scenarios/templates/sensor15x15-16.txt\n"
      << "actor: {start: [30, 4], goal: [30, 44], window: [5, 5], noise_variance: 1.0e-3}\n"
      << "sensor:\n  start: [8, 8]\n  window: [15, 15]\n  horizon: 40\n"
      << "  path: {pattern: lawnmower, lane_direction: east, shift_direction: south, lane_length: 32, lane_spacing: 8}\n"
      << "channel: {noise_variance: 1.0e-4, timeout: 2.0}\n"
      << "planner: {epsilon: 0.201, a: 0.025}\n"
      << "prior: {mean: 0.2}\n"
      << "encoder: {sigma: 20, lambda_per_cell: 0.02}\n"
      << "bits: {value: 12, index: 4}\n"
      << extra;
  return (folder / "scenario.yaml").string();
}

}  // namespace mapcomm::testing
