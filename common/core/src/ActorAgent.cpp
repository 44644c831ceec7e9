#include "mapcomm/core/ActorAgent.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/Elapsed.hpp"
#include "mapcomm/core/RandomStreams.hpp"
#include "mapcomm/core/WireAwareEncoder.hpp"
#include "mapcomm/core/PathWeights.hpp"

namespace mapcomm {
namespace {

std::vector<Cell> toCells(const GridShape& grid, const std::vector<int>& path) {
  std::vector<Cell> cells;
  cells.reserve(path.size());
  for (int j : path) cells.push_back(grid.cellAt(j));
  return cells;
}

}  // namespace

ActorAgent::ActorAgent(const Scenario& scenario, const GridMap& truth, const Codebook* codebook, Framework framework,
                       std::uint64_t seed, const DecoderFactory& decoderFactory)
    : scenario_(scenario),
      truth_(truth),
      codebook_(codebook),
      framework_(framework),
      quantizer_(scenario.bits.value),
      decoder_(decoderFactory(truth.shape(), scenario.priorMean)),
      planner_(truth.shape(), scenario.planner, std::min(1.0, std::max(0.0, scenario.priorMean))),
      noise_(streamSeed(seed, StreamPurpose::ActorNoise)),
      targetWalk_(streamSeed(seed, StreamPurpose::TargetWalk)),
      maxSteps_(scenario.maxSteps(truth.shape())),
      position_(scenario.actor.start),
      goal_(scenario.actor.goal) {
  if (framework != Framework::Uninformed) {
    SensorLinkState link;
    link.positions = lawnmowerPositions(scenario.sensor.start, scenario.sensor.path, scenario.sensor.horizon);
    links_.push_back(std::move(link));
  }
  if (framework != Framework::Uninformed && codebook == nullptr)
    throw std::invalid_argument("the AS and FI frameworks need a codebook");
  // pi*_{-1}: the plan on the prior, before any measurement.
  const auto start = SteadyClock::now();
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
  const auto start = SteadyClock::now();
  std::normal_distribution<double> noise(0.0, std::sqrt(scenario_.actor.noiseVariance));
  for (int j : windowCells(grid, scenario_.actor.window, position_))
    decoder_->addDirect(j, truth_.at(j) + noise(noise_), scenario_.actor.noiseVariance);
  current_.decoderMs += millisecondsSince(start);

  stepPlanPath_ = toCells(grid, plan_);
  for (std::size_t i = 0; i < links_.size(); ++i) {
    SensorLinkState& link = links_[i];
    link.stepTrail.clear();
    if (framework_ != Framework::WireAware) continue;
    if (exchangeDue(i)) {
      link.stepTrail = std::move(link.trail);
      link.trail.clear();
    } else {
      link.trail.push_back(position_);
    }
  }
  if (links_.empty()) {
    PlanPacket packet;
    packet.step = static_cast<std::uint32_t>(step_);
    packet.actorPosition = position_;
    packet.path = stepPlanPath_;
    return packet;
  }
  return planFor(0);
}

PlanPacket ActorAgent::planFor(std::size_t sensor) const {
  const SensorLinkState& link = links_.at(sensor);
  PlanPacket packet;
  packet.step = static_cast<std::uint32_t>(step_);
  packet.actorPosition = position_;
  packet.path = stepPlanPath_;
  packet.ackedStep = link.lastApplied;
  packet.trail = link.stepTrail;
  return packet;
}

bool ActorAgent::exchangeDue(std::size_t sensor) const {
  return framework_ != Framework::WireAware || static_cast<std::uint32_t>(step_) == links_.at(sensor).nextExchange;
}

PlanFrame ActorAgent::encodePlan(const PlanPacket& plan, std::size_t sensor) const {
  // The Sensor holds the plan it answered with the abstraction we acknowledge.
  const SensorLinkState& link = links_.at(sensor);
  const std::vector<Cell>* reference = link.lastApplied ? &link.lastAppliedPlanPath : nullptr;
  return PlanFrame{plan.step, encodePlanBody(plan, reference, truth_.shape(), framework_ == Framework::WireAware)};
}

std::optional<Rejection> ActorAgent::applyAbstraction(const AbstractionPacket& packet, std::size_t sensor) {
  if (framework_ == Framework::Uninformed) return Rejection{"the U framework takes no abstraction"};
  SensorLinkState& link = links_.at(sensor);
  if (packet.step != static_cast<std::uint32_t>(step_))
    return Rejection{"abstraction for step " + std::to_string(packet.step) + " at step " + std::to_string(step_)};
  if (current_.informed) return Rejection{"duplicate abstraction for step " + std::to_string(packet.step)};
  if (packet.step >= link.positions.size())
    return Rejection{"abstraction for step " + std::to_string(packet.step) + " beyond the Sensor's horizon " +
                     std::to_string(link.positions.size())};
  const auto start = SteadyClock::now();
  const Cell sensorPosition = link.positions[packet.step];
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
  link.nextExchange = packet.step + static_cast<std::uint32_t>(decoded.interval);
  link.lastApplied = packet.step;
  link.lastAppliedPlanPath = stepPlanPath_;
  return std::nullopt;
}

PlanPacket ActorAgent::finishedPacket(std::size_t sensor) const {
  PlanPacket packet;
  packet.step = static_cast<std::uint32_t>(step_);
  packet.actorPosition = position_;
  packet.ackedStep = links_.at(sensor).lastApplied;
  packet.finished = true;
  return packet;
}

StepRecord ActorAgent::endStep() {
  const GridShape& grid = truth_.shape();
  auto start = SteadyClock::now();
  const std::vector<int>& changed = decoder_->update();
  current_.decoderMs += millisecondsSince(start);

  start = SteadyClock::now();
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

}  // namespace mapcomm
