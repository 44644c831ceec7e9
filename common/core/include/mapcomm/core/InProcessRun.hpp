#pragma once
// The frameworks' step loop in one process: the same agents and packets as the DDS run.
#include <cstdint>
#include <functional>
#include <vector>

#include "mapcomm/core/ActorAgent.hpp"
#include "mapcomm/core/RunSummary.hpp"

namespace mapcomm {

struct InProcessResult {
  RunSummary summary;
  std::vector<StepRecord> steps;
  std::vector<double> finalEstimate;   // projected
  std::vector<int> actorTraversed;     // cells entered
  std::vector<Cell> sensorPositions;   // p^S_t for the steps the Sensor sent
  double firstPlanMs = 0.0;            // pi*_{-1} on the prior, not among the steps' plannerMs
};

/// Called after every step's endStep with the Actor, the plan packet it sent at the start of
/// the step and the step's record (for example to draw the run, tools/replay). It must not
/// change the Actor's state other than through reads of its decoder's estimate.
using StepObserver = std::function<void(ActorAgent& actor, const PlanPacket& plan, const StepRecord& record)>;

/// Runs until the Actor is done, or until `stopRequested` (polled before each step) says stop:
/// then the result holds the steps so far.
InProcessResult runInProcess(const Scenario& scenario, const GridMap& truth, const Codebook& codebook,
                             Framework framework, std::uint64_t seed,
                             const DecoderFactory& decoderFactory = kalmanDecoderFactory(),
                             const StepObserver& observer = {}, const std::function<bool()>& stopRequested = {});

}  // namespace mapcomm
