#include "mapcomm/core/Agents.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "mapcomm/core/BitPacking.hpp"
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

bool adjacent(const Cell& a, const Cell& b) { return std::abs(a.row - b.row) + std::abs(a.col - b.col) == 1; }

}  // namespace

std::vector<std::uint8_t> encodePayload(int theta, const std::vector<std::uint32_t>& codes, Framework framework,
                                        const BitParams& bits) {
  BitWriter writer;
  if (framework != Framework::FullInformation) writer.write(static_cast<std::uint32_t>(theta), bits.index);
  for (std::uint32_t code : codes) writer.write(code, bits.value);
  return writer.bytes();
}

std::optional<Rejection> decodeAbstraction(const AbstractionPacket& packet, const GridShape& grid,
                                           const Codebook& codebook, Framework framework, const BitParams& bits,
                                           DecodedAbstraction& out) {
  if (!grid.contains(packet.sensorPosition))
    return Rejection{"sensor position " + toString(packet.sensorPosition) + " is off the map"};
  BitReader reader(packet.payload);
  std::uint32_t theta = 0;
  if (framework == Framework::FullInformation) {
    theta = static_cast<std::uint32_t>(codebook.fullResolutionIndex());
  } else if (!reader.read(bits.index, theta)) {
    return Rejection{"payload of " + std::to_string(packet.payload.size()) + " bytes has no template index"};
  }
  if (theta >= static_cast<std::uint32_t>(codebook.size()))
    return Rejection{"template index " + std::to_string(theta) + " out of range (codebook has " +
                     std::to_string(codebook.size()) + ")"};
  std::vector<AbstractionRow> rows = abstractionRows(grid, codebook, static_cast<int>(theta), packet.sensorPosition);
  const long long expectedBits =
      static_cast<long long>(rows.size()) * bits.value + (framework == Framework::FullInformation ? 0 : bits.index);
  if (packet.payload.size() != bytesForBits(expectedBits))
    return Rejection{"payload has " + std::to_string(packet.payload.size()) + " bytes, template " +
                     std::to_string(theta) + " at " + toString(packet.sensorPosition) + " needs " +
                     std::to_string(bytesForBits(expectedBits))};
  out.codes.clear();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::uint32_t code = 0;
    reader.read(bits.value, code);  // length checked above
    out.codes.push_back(code);
  }
  out.theta = static_cast<int>(theta);
  out.rows = std::move(rows);
  out.bits = expectedBits;
  return std::nullopt;
}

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
      goal_(scenario.actor.goal),
      appliedStep_(static_cast<std::size_t>(std::max(scenario.sensor.horizon, 0)), 0) {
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
  packet.appliedSteps = newlyApplied_;
  newlyApplied_.clear();
  return packet;
}

std::optional<Rejection> ActorAgent::applyAbstraction(const AbstractionPacket& packet) {
  if (framework_ == Framework::Uninformed) return Rejection{"the U framework takes no abstraction"};
  if (packet.step != static_cast<std::uint32_t>(step_)) {
    const bool seen = packet.step < appliedStep_.size() && appliedStep_[packet.step];
    return Rejection{(seen ? "duplicate of step " : "step out of order: got ") + std::to_string(packet.step) +
                     ", expected " + std::to_string(step_)};
  }
  if (current_.informed || (packet.step < appliedStep_.size() && appliedStep_[packet.step]))
    return Rejection{"duplicate abstraction for step " + std::to_string(packet.step)};
  if (packet.step >= appliedStep_.size())
    return Rejection{"abstraction for step " + std::to_string(packet.step) + " beyond the Sensor's horizon " +
                     std::to_string(appliedStep_.size())};
  const auto start = Clock::now();
  DecodedAbstraction decoded;
  if (auto rejection = decodeAbstraction(packet, truth_.shape(), *codebook_, framework_, scenario_.bits, decoded))
    return rejection;
  const double variance = scenario_.channel.noiseVariance + quantizer_.variance();
  for (std::size_t i = 0; i < decoded.rows.size(); ++i)
    decoder_->addAverage(decoded.rows[i].cells, quantizer_.decode(decoded.codes[i]), variance);
  current_.decoderMs += millisecondsSince(start);
  current_.informed = true;
  current_.sensorPosition = packet.sensorPosition;
  current_.theta = decoded.theta;
  current_.k = static_cast<int>(decoded.rows.size());
  current_.bits = decoded.bits;
  current_.payloadBytes = packet.payload.size();
  appliedStep_[packet.step] = 1;
  newlyApplied_.push_back(packet.step);
  return std::nullopt;
}

PlanPacket ActorAgent::finishedPacket() const {
  PlanPacket packet;
  packet.step = static_cast<std::uint32_t>(step_);
  packet.actorPosition = position_;
  packet.appliedSteps = newlyApplied_;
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
      mirror_(truth.shape(), scenario.priorMean),
      pathConverter_(truth.shape(), scenario.encoder.sigma),
      sensed_(truth.shape()),
      noise_(streamSeed(seed, kChannelNoiseStream)),
      positions_(lawnmowerPositions(scenario.sensor.start, scenario.sensor.path, scenario.sensor.horizon)),
      actorReadings_(static_cast<std::size_t>(truth.shape().cellCount()), 0),
      mirroredReadings_(static_cast<std::size_t>(truth.shape().cellCount()), 0) {
  if (framework == Framework::Uninformed) throw std::invalid_argument("the U framework runs no Sensor");
}

std::optional<Rejection> SensorAgent::checkPlan(const PlanPacket& plan, std::uint32_t expectedStep) const {
  const GridShape& grid = truth_.shape();
  if (plan.finished) return std::nullopt;
  if (plan.step != expectedStep)
    return Rejection{(plan.step < expectedStep ? "stale or duplicate plan for step " : "plan out of order: step ") +
                     std::to_string(plan.step) + ", expected " + std::to_string(expectedStep)};
  if (!grid.contains(plan.actorPosition)) return Rejection{"actor position " + toString(plan.actorPosition) + " is off the map"};
  for (std::size_t i = 0; i < plan.path.size(); ++i) {
    if (!grid.contains(plan.path[i])) return Rejection{"path cell " + std::to_string(i) + " is off the map"};
    if (i > 0 && !adjacent(plan.path[i - 1], plan.path[i]))
      return Rejection{"path is not 4-connected at cell " + std::to_string(i)};
  }
  if (!plan.path.empty() && plan.path.front() != plan.actorPosition)
    return Rejection{"path does not start at the actor position"};
  for (std::uint32_t s : plan.appliedSteps) {
    if (s >= expectedStep) return Rejection{"plan confirms abstraction step " + std::to_string(s) + " not yet sent"};
  }
  return std::nullopt;
}

void SensorAgent::applyConfirmed(const std::vector<std::uint32_t>& steps) {
  const double variance = scenario_.channel.noiseVariance + quantizer_.variance();
  for (std::uint32_t s : steps) {
    auto it = sent_.find(s);
    if (it == sent_.end()) continue;  // already applied, or never sent
    for (std::size_t i = 0; i < it->second.rows.size(); ++i)
      mirror_.addAverage(it->second.rows[i].cells, it->second.values[i], variance);
    sent_.erase(it);
  }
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
  applyConfirmed(plan.appliedSteps);
  const std::vector<int> actorCells = windowCells(grid, scenario_.actor.window, plan.actorPosition);
  for (int j : actorCells) ++actorReadings_[static_cast<std::size_t>(j)];
  addActorOverlap(actorCells);

  const Cell here = positions_.at(plan.step);
  const std::vector<int> sensorCells = windowCells(grid, codebook_.window(), here);
  for (int j : sensorCells) sensed_.sense(j, truth_.at(j));  // noise-free perception
  addActorOverlap(sensorCells);

  int theta = codebook_.fullResolutionIndex();
  if (framework_ == Framework::AbstractionSelection) {
    std::vector<int> path;
    path.reserve(plan.path.size());
    for (const Cell& c : plan.path) path.push_back(grid.index(c));
    pathConverter_.setPath(path);
    const auto weight = [this](int cell) { return pathConverter_.weight(cell); };
    const double variance = scenario_.channel.noiseVariance + quantizer_.variance();
    EncoderChoice choice =
        selectAbstraction(mirror_, sensed_, weight, codebook_, here, variance, scenario_.encoder.lambdaPerCell);
    theta = choice.theta;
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
  packet.sensorPosition = here;
  packet.payload = encodePayload(theta, codes, framework_, scenario_.bits);
  sent_[plan.step] = std::move(sent);
  lastTheta_ = theta;
  lastEncoderMs_ = millisecondsSince(start);
  return packet;
}

}  // namespace mapcomm
