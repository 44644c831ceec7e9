#include "mapcomm/core/SensorAgent.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/Elapsed.hpp"
#include "mapcomm/core/RandomStreams.hpp"
#include "mapcomm/core/WireAwareEncoder.hpp"
#include "mapcomm/core/PathWeights.hpp"

namespace mapcomm {

SensorAgent::SensorAgent(const Scenario& scenario, const GridMap& truth, const Codebook& codebook, Framework framework,
                         std::uint64_t seed)
    : scenario_(scenario),
      truth_(truth),
      codebook_(codebook),
      framework_(framework),
      quantizer_(scenario.bits.value),
      mirror_(truth.shape(), scenario.priorMean, kalmanFactorisation(scenario.decoder)),
      pathConverter_(truth.shape(), scenario.encoder.sigma),
      sensed_(truth.shape()),
      noise_(streamSeed(seed, StreamPurpose::ChannelNoise)),
      positions_(lawnmowerPositions(scenario.sensor.start, scenario.sensor.path, scenario.sensor.horizon)),
      actorReadings_(static_cast<std::size_t>(truth.shape().cellCount()), 0),
      mirroredReadings_(static_cast<std::size_t>(truth.shape().cellCount()), 0) {
  if (framework == Framework::Uninformed) throw std::invalid_argument("the U framework runs no Sensor");
}

std::optional<Rejection> SensorAgent::decodePlan(const PlanFrame& frame, PlanPacket& out) const {
  const auto lookup = [this](std::uint32_t step) -> const std::vector<Cell>* {
    const auto it = answeredPaths_.find(step);
    return it == answeredPaths_.end() ? nullptr : &it->second;
  };
  return decodePlanBody(frame, truth_.shape(), lookup, out, framework_ == Framework::WireAware);
}

void SensorAgent::applyAcknowledged(std::uint32_t planStep, const std::optional<std::uint32_t>& ackedStep) {
  // Stop-and-wait (docs/protocol.md): the Actor applies an abstraction only at its own step, so of
  // the abstractions sent before this plan it applied exactly the acknowledged one, if any.
  if (ackedStep) {
    const auto it = sent_.find(*ackedStep);
    if (it != sent_.end()) {
      const double variance = scenario_.channel.noiseVariance + quantizer_.variance();
      for (std::size_t i = 0; i < it->second.rows.size(); ++i)
        mirror_.addAverage(it->second.rows[i].cells, it->second.values[i], variance);
    }
    answeredPaths_.erase(answeredPaths_.begin(), answeredPaths_.lower_bound(*ackedStep));
  }
  sent_.erase(sent_.begin(), sent_.lower_bound(planStep));
}

void SensorAgent::addActorOverlap(const std::vector<int>& cells) {
  // The Actor's readings of cells the Sensor has sensed, simulated with v = 0 and V^A.
  for (int j : cells) {
    const std::size_t js = static_cast<std::size_t>(j);
    const int missing = actorReadings_[js] - mirroredReadings_[js];
    if (missing <= 0 || !sensed_.sensed[js]) continue;
    mirror_.addDirect(j, sensed_.values[js], scenario_.actor.noiseVariance, missing);
    mirroredReadings_[js] = actorReadings_[js];
  }
}

void SensorAgent::forceTemplate(std::optional<int> theta) {
  if (theta && !sendsTemplateIndex(framework_))
    throw std::invalid_argument("the " + toString(framework_) + " framework sends no template index: its Sensor sends the full resolution");
  if (theta && (*theta < 0 || *theta >= codebook_.size()))
    throw std::out_of_range("template " + std::to_string(*theta) + " is not in the codebook (0.." +
                            std::to_string(codebook_.size() - 1) + ")");
  forcedTheta_ = theta;
}

AbstractionPacket SensorAgent::respond(const PlanPacket& plan) {
  const GridShape& grid = truth_.shape();
  const auto start = SteadyClock::now();
  applyAcknowledged(plan.step, plan.ackedStep);
  answeredPaths_[plan.step] = plan.path;
  // The Actor's readings since the last exchange (ASW: along its trail), then the Sensor's own
  // windows since then (it kept measuring), in step order.
  auto addActorReadings = [&](const Cell& at) {
    const std::vector<int> actorCells = windowCells(grid, scenario_.actor.window, at);
    for (int j : actorCells) ++actorReadings_[static_cast<std::size_t>(j)];
    addActorOverlap(actorCells);
  };
  for (const Cell& at : plan.trail) addActorReadings(at);
  addActorReadings(plan.actorPosition);
  const std::uint32_t firstUnsensed = lastExchange_ ? *lastExchange_ + 1 : 0;
  for (std::uint32_t s = firstUnsensed; s <= plan.step; ++s) {
    const std::vector<int> sensorCells = windowCells(grid, codebook_.window(), positions_.at(s));
    for (int j : sensorCells) sensed_.sense(j, truth_.at(j));  // noise-free perception
    addActorOverlap(sensorCells);
  }
  const Cell here = positions_.at(plan.step);

  int theta = codebook_.fullResolutionIndex();
  int interval = 1;
  if (sendsTemplateIndex(framework_)) {
    std::vector<int> path;
    path.reserve(plan.path.size());
    for (const Cell& c : plan.path) path.push_back(grid.index(c));
    pathConverter_.setPath(path);
    const auto weight = [this](int cell) { return pathConverter_.weight(cell); };
    const double variance = scenario_.channel.noiseVariance + quantizer_.variance();
    EncoderChoice choice =
        selectAbstraction(mirror_, sensed_, weight, codebook_, here, variance, scenario_.encoder.lambdaPerCell);
    theta = choice.theta;
    if (framework_ == Framework::WireAware) {
      // The next exchange comes before the horizon T^S (the Actor says farewell at T^S).
      const int stepsLeft = horizon() - 1 - static_cast<int>(plan.step);
      const WireAwareChoice wire =
          selectWireAware(choice, scenario_.encoder, scenario_.bits, std::max(1, std::min(scenario_.encoder.maxInterval, stepsLeft)));
      theta = wire.theta;
      interval = wire.interval;
    }
    if (forcedTheta_) theta = *std::exchange(forcedTheta_, std::nullopt);
    lastCosts_ = std::move(choice.costs);
  } else {
    lastCosts_.clear();
  }
  SentAbstraction sent;
  sent.rows = abstractionRows(grid, codebook_, theta, here);
  const std::vector<double> exact = applyRows(sent.rows, sensed_.values);
  std::normal_distribution<double> noise(0.0, std::sqrt(scenario_.channel.noiseVariance));
  std::vector<std::uint32_t> codes;
  codes.reserve(exact.size());
  for (double value : exact) {
    codes.push_back(quantizer_.encode(value + noise(noise_)));
    sent.values.push_back(quantizer_.decode(codes.back()));
  }
  AbstractionPacket packet;
  packet.step = plan.step;
  packet.payload = encodePayload(theta, codes, framework_, scenario_.bits, interval);
  sent_[plan.step] = std::move(sent);
  lastExchange_ = plan.step;
  nextExchange_ = plan.step + static_cast<std::uint32_t>(interval);
  lastTheta_ = theta;
  lastEncoderMs_ = millisecondsSince(start);
  return packet;
}

}  // namespace mapcomm
