#pragma once
// The frameworks' step loop in one process: the same agents and packets as the DDS run.
#include <cstdint>
#include <vector>

#include "mapcomm/core/Agents.hpp"
#include "mapcomm/core/RunSummary.hpp"

namespace mapcomm {

struct InProcessResult {
  RunSummary summary;
  std::vector<StepRecord> steps;
  std::vector<double> finalEstimate;   // projected
  std::vector<int> actorTraversed;     // cells entered
  std::vector<Cell> sensorPositions;   // p^S_t for the steps the Sensor sent
};

InProcessResult runInProcess(const Scenario& scenario, const GridMap& truth, const Codebook& codebook,
                             Framework framework, std::uint64_t seed,
                             const DecoderFactory& decoderFactory = kalmanDecoderFactory());

}  // namespace mapcomm
