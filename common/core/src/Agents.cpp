#include "mapcomm/core/Agents.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/WireAwareEncoder.hpp"
#include "mapcomm/core/PathWeights.hpp"

namespace mapcomm {
namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Independent, reproducible streams per purpose, derived from the run's seed.
std::uint64_t streamSeed(std::uint64_t seed, std::uint32_t purpose) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), purpose};
  std::uint32_t words[2];
  sequence.generate(words, words + 2);
  return (static_cast<std::uint64_t>(words[0]) << 32) | words[1];
}
constexpr std::uint32_t kActorNoiseStream = 1, kTargetStream = 2, kChannelNoiseStream = 3;

std::vector<Cell> toCells(const GridShape& grid, const std::vector<int>& path) {
  std::vector<Cell> cells;
  cells.reserve(path.size());
  for (int j : path) cells.push_back(grid.cellAt(j));
  return cells;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
ActorAgent::ActorAgent(const Scenario& scenario, const GridMap& truth, const Codebook* codebook, Framework framework,
                       std::uint64_t seed, const DecoderFactory& decoderFactory)
    : scenario_(scenario),
      truth_(truth),
      codebook_(codebook),
      framework_(framework),
      quantizer_(scenario.bits.value),
      decoder_(decoderFactory(truth.shape(), scenario.priorMean)),
      planner_(truth.shape(), scenario.planner, std::min(1.0, std::max(0.0, scenario.priorMean))),
      noise_(streamSeed(seed, kActorNoiseStream)),
      targetWalk_(streamSeed(seed, kTargetStream)),
      maxSteps_(scenario.maxSteps(truth.shape())),
      position_(scenario.actor.start),
      goal_(scenario.actor.goal) {
  if (framework != Framework::Uninformed)
    sensorPositions_ = lawnmowerPositions(scenario.sensor.start, scenario.sensor.path, scenario.sensor.horizon);
  if (framework != Framework::Uninformed && codebook == nullptr)
    throw std::invalid_argument("the AS and FI frameworks need a codebook");
  // pi*_{-1}: the plan on the prior, before any measurement.
  const auto start = Clock::now();
  plan_ = planner_.plan(position_, goal_).path;
  firstPlanMs_ = millisecondsSince(start);
  if (position_ == goal_) {
    done_ = true;
    reachedGoal_ = true;
  }
}

PlanPacket ActorAgent::beginStep() {
  const GridShape& grid = truth_.shape();
  if (scenario_.actor.goalMoves && step_ > 0 && step_ % 2 == 0) {
    // The target's random walk: one move to a uniformly chosen traversable 4-neighbour.
    std::vector<Cell> options;
    const Cell moves[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    for (const Cell& m : moves) {
      const Cell next{goal_.row + m.row, goal_.col + m.col};
      if (grid.contains(next) && truth_.at(next) <= scenario_.planner.epsilon) options.push_back(next);
    }
    if (!options.empty()) {
      std::uniform_int_distribution<std::size_t> pick(0, options.size() - 1);
      goal_ = options[pick(targetWalk_)];
    }
  }
  current_ = StepRecord{};
  current_.step = step_;
  current_.actorPosition = position_;
  current_.goal = goal_;
  const auto start = Clock::now();
  std::normal_distribution<double> noise(0.0, std::sqrt(scenario_.actor.noiseVariance));
  for (int j : windowCells(grid, scenario_.actor.window, position_))
    decoder_->addDirect(j, truth_.at(j) + noise(noise_), scenario_.actor.noiseVariance);
  current_.decoderMs += millisecondsSince(start);

  PlanPacket packet;
  packet.step = static_cast<std::uint32_t>(step_);
  packet.actorPosition = position_;
  packet.path = toCells(grid, plan_);
  packet.ackedStep = lastApplied_;
  if (framework_ == Framework::WireAware) {
    if (exchangeDue()) {
      packet.trail = std::move(trail_);
      trail_.clear();
    } else {
      trail_.push_back(position_);
    }
  }
  stepPlanPath_ = packet.path;
  return packet;
}

PlanFrame ActorAgent::encodePlan(const PlanPacket& plan) const {
  // The Sensor holds the plan it answered with the abstraction we acknowledge.
  const std::vector<Cell>* reference = lastApplied_ ? &lastAppliedPlanPath_ : nullptr;
  return PlanFrame{plan.step, encodePlanBody(plan, reference, truth_.shape(), framework_ == Framework::WireAware)};
}

std::optional<Rejection> ActorAgent::applyAbstraction(const AbstractionPacket& packet) {
  if (framework_ == Framework::Uninformed) return Rejection{"the U framework takes no abstraction"};
  if (packet.step != static_cast<std::uint32_t>(step_))
    return Rejection{"abstraction for step " + std::to_string(packet.step) + " at step " + std::to_string(step_)};
  if (current_.informed) return Rejection{"duplicate abstraction for step " + std::to_string(packet.step)};
  if (packet.step >= sensorPositions_.size())
    return Rejection{"abstraction for step " + std::to_string(packet.step) + " beyond the Sensor's horizon " +
                     std::to_string(sensorPositions_.size())};
  const auto start = Clock::now();
  const Cell sensorPosition = sensorPositions_[packet.step];
  DecodedAbstraction decoded;
  if (auto rejection =
          decodeAbstraction(packet, sensorPosition, truth_.shape(), *codebook_, framework_, scenario_.bits, decoded))
    return rejection;
  const double variance = scenario_.channel.noiseVariance + quantizer_.variance();
  for (std::size_t i = 0; i < decoded.rows.size(); ++i)
    decoder_->addAverage(decoded.rows[i].cells, quantizer_.decode(decoded.codes[i]), variance);
  current_.decoderMs += millisecondsSince(start);
  current_.informed = true;
  current_.sensorPosition = sensorPosition;
  current_.theta = decoded.theta;
  current_.k = static_cast<int>(decoded.rows.size());
  current_.bits = decoded.bits;
  current_.packedBytes = packet.payload.size();
  current_.interval = decoded.interval;
  nextExchange_ = packet.step + static_cast<std::uint32_t>(decoded.interval);
  lastApplied_ = packet.step;
  lastAppliedPlanPath_ = stepPlanPath_;
  return std::nullopt;
}

PlanPacket ActorAgent::finishedPacket() const {
  PlanPacket packet;
  packet.step = static_cast<std::uint32_t>(step_);
  packet.actorPosition = position_;
  packet.ackedStep = lastApplied_;
  packet.finished = true;
  return packet;
}

StepRecord ActorAgent::endStep() {
  const GridShape& grid = truth_.shape();
  auto start = Clock::now();
  const std::vector<int>& changed = decoder_->update();
  current_.decoderMs += millisecondsSince(start);

  start = Clock::now();
  for (int cell : changed) planner_.setEstimate(cell, decoder_->projectedMeanAt(cell));
  const PlanResult result = planner_.plan(position_, goal_);
  current_.plannerMs = millisecondsSince(start);
  if (result.status == PlanStatus::Found && result.path.size() > 1) {
    position_ = grid.cellAt(result.path[1]);
    const int entered = result.path[1];
    current_.enteredCost = truth_.at(entered) + scenario_.planner.a;
    accumulatedCost_ += current_.enteredCost;
    traversed_.push_back(entered);
    plan_.assign(result.path.begin() + 1, result.path.end());
  } else {
    plan_ = result.path;  // no path (or already at the goal): stay
  }
  ++step_;
  if (position_ == goal_) {
    done_ = true;
    reachedGoal_ = true;
  } else if (step_ >= maxSteps_) {
    done_ = true;
  }
  return current_;
}

// ---------------------------------------------------------------------------------------------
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
      noise_(streamSeed(seed, kChannelNoiseStream)),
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

AbstractionPacket SensorAgent::respond(const PlanPacket& plan) {
  const GridShape& grid = truth_.shape();
  const auto start = Clock::now();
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
