#pragma once
// Metrics of one run (the paper's equations 12-13 and the timings).
#include <cstdint>
#include <string>
#include <vector>

#include "mapcomm/core/Agents.hpp"

namespace mapcomm {

struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
};
/// Nearest-rank percentiles of `samples` (zeros if empty).
Percentiles percentiles(std::vector<double> samples);

struct RunSummary {
  std::string framework;
  std::uint64_t seed = 0;
  int steps = 0;
  bool reachedGoal = false;
  double accumulatedCost = 0.0;      // C
  long long bitsTotal = 0;           // B
  long long packedBytesTotal = 0;    // packed_bytes of all applied abstractions
  long long cdrBytesTotal = 0;       // cdr_bytes (serialized samples) of all applied abstractions
  int messages = 0;                  // abstractions applied
  int rejectedSamples = 0;          // malformed, inconsistent, or for a past-unseen / future step
  int duplicateSamples = 0;         // resent or stale samples of steps already handled (ignored)
  int foreignSamples = 0;           // samples of another session (another pair on the domain)
  int planResends = 0;              // plans sent again because no abstraction came in time
  int sensorTimeouts = 0;
  Percentiles decoderMs, encoderMs, plannerMs;
};

/// Fills the step-derived fields (steps, cost, bits, messages, timing percentiles).
RunSummary summarise(const std::vector<StepRecord>& steps, const std::string& framework, std::uint64_t seed,
                     bool reachedGoal, double accumulatedCost);

}  // namespace mapcomm
