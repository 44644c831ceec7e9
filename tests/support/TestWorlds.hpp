#pragma once
// Analytic test worlds and seeded helpers shared by the core tests.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::testing {

/// Smooth terrain in [0, 1] with a few ridges: low valleys, high walls.
inline GridMap ridgeWorld(int rows, int cols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 6.28);
  const double p1 = phase(rng), p2 = phase(rng);
  std::vector<double> values(static_cast<std::size_t>(rows * cols));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double v = 0.5 + 0.35 * std::sin(0.35 * r + p1) * std::cos(0.27 * c + p2);
      values[static_cast<std::size_t>(r * cols + c)] = std::min(1.0, std::max(0.0, v));
    }
  return GridMap(GridShape{rows, cols}, std::move(values));
}

inline std::string seedMessage(std::uint64_t seed) { return "seed = " + std::to_string(seed); }

}  // namespace mapcomm::testing
