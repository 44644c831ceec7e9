#pragma once
// decoder_timing.csv: one row per (horizon, decoder) run; read back to resume a series.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mapcomm::decoder_timing {

/// One (horizon, decoder) run. status: "ok", or "timeout" (the statistics of the steps completed
/// before the run was killed; no cost, bits or goal).
struct Row {
  int horizon = 0;
  std::string decoder, status;
  int steps = 0;
  double meanMs = 0.0, p50Ms = 0.0, p99Ms = 0.0;
  std::optional<double> cost;
  std::optional<long long> bits;
  std::optional<bool> reachedGoal;
  std::uint64_t seed = 0;
  double wallSeconds = 0.0;
};

/// The rows of an existing CSV (none if it does not exist); lines that do not parse are ignored.
std::vector<Row> readCsv(const std::string& path);

/// The whole CSV: the header, then one line per row.
std::string csvText(const std::vector<Row>& rows);

}  // namespace mapcomm::decoder_timing
