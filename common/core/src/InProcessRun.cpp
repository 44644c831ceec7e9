#include "mapcomm/core/InProcessRun.hpp"

#include <memory>

namespace mapcomm {

InProcessResult runInProcess(const Scenario& scenario, const GridMap& truth, const Codebook& codebook,
                             Framework framework, std::uint64_t seed, const DecoderFactory& decoderFactory,
                             const StepObserver& observer, const std::function<bool()>& stopRequested) {
  ActorAgent actor(scenario, truth, &codebook, framework, seed, decoderFactory);
  std::unique_ptr<SensorAgent> sensor;
  if (framework != Framework::Uninformed) sensor = std::make_unique<SensorAgent>(scenario, truth, codebook, framework, seed);
  InProcessResult result;
  result.firstPlanMs = actor.firstPlanMs();
  while (!actor.done() && !(stopRequested && stopRequested())) {
    const PlanPacket plan = actor.beginStep();
    double encoderMs = 0.0;
    if (sensor && plan.step < static_cast<std::uint32_t>(sensor->horizon()) && actor.exchangeDue()) {
      // The plan goes through its wire coding, as over DDS.
      PlanPacket received;
      if (auto problem = sensor->decodePlan(actor.encodePlan(plan), received))
        throw std::logic_error("in-process plan rejected: " + problem->reason);
      const AbstractionPacket packet = sensor->respond(received);
      encoderMs = sensor->lastEncoderMs();
      if (auto problem = actor.applyAbstraction(packet))
        throw std::logic_error("in-process abstraction rejected: " + problem->reason);
    }
    StepRecord record = actor.endStep();
    if (record.informed) result.sensorPositions.push_back(record.sensorPosition);
    record.encoderMs = encoderMs;
    result.steps.push_back(record);
    if (observer) observer(actor, plan, record);
  }
  result.summary = summarise(result.steps, toString(framework), seed, actor.reachedGoal(), actor.accumulatedCost());
  result.finalEstimate = actor.decoder().projectedMean();
  result.actorTraversed = actor.traversed();
  return result;
}

}  // namespace mapcomm
