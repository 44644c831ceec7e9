#include "mapcomm/core/InProcessRun.hpp"

#include <memory>

#include "mapcomm/core/ActorLoop.hpp"
#include "mapcomm/core/InProcessSensorChannel.hpp"

namespace mapcomm {

InProcessResult runInProcess(const Scenario& scenario, const GridMap& truth, const Codebook& codebook,
                             Framework framework, std::uint64_t seed, const DecoderFactory& decoderFactory,
                             const StepObserver& observer, const std::function<bool()>& stopRequested) {
  ActorAgent actor(scenario, truth, &codebook, framework, seed, decoderFactory);
  std::unique_ptr<SensorAgent> sensor;
  std::unique_ptr<InProcessSensorChannel> channel;
  ActorLoop loop(actor);
  if (framework != Framework::Uninformed) {
    sensor = std::make_unique<SensorAgent>(scenario, truth, codebook, framework, seed);
    channel = std::make_unique<InProcessSensorChannel>(*sensor);
    loop.addSensor(channel.get(), LinkStatus::Paired);
  }
  InProcessResult result;
  result.firstPlanMs = actor.firstPlanMs();
  while (!loop.done() && !(stopRequested && stopRequested())) {
    const LoopStep step = loop.step();
    if (step.record.informed) result.sensorPositions.push_back(step.record.sensorPosition);
    result.steps.push_back(step.record);
    if (observer) observer(actor, step.plan, step.record);
  }
  result.summary = summarise(result.steps, framework, seed, actor.reachedGoal(), actor.accumulatedCost());
  result.finalEstimate = actor.decoder().projectedMean();
  result.actorTraversed = actor.traversed();
  return result;
}

}  // namespace mapcomm
