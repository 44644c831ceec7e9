#pragma once
// The two robots' per-step logic, independent of any transport (the paper's Fig. 3).
//
// Step t:
//   1. Actor::beginStep: the Actor measures its window at p^A_t (noise V^A) and updates its
//      decoder; it returns the plan packet (p^A_t and pi*_{t-1}).
//   2. Sensor::respond (steps t < T^S, AS and FI only): the Sensor moves to p^S_t, senses,
//      updates its mirror with the confirmed abstractions and the overlap with the Actor's
//      sensing, selects theta_t and returns the bit-packed abstraction packet.
//   3. Actor::applyAbstraction: validated, decoded and fused with V^S + quantisation variance.
//   4. Actor::endStep: projection, replanning pi*_t, one move along it, metrics.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mapcomm/core/Abstraction.hpp"
#include "mapcomm/core/Codebook.hpp"
#include "mapcomm/core/Encoder.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/IncrementalPlanner.hpp"
#include "mapcomm/core/MapDecoder.hpp"
#include "mapcomm/core/MapEstimator.hpp"
#include "mapcomm/core/Messages.hpp"
#include "mapcomm/core/PathPlanner.hpp"
#include "mapcomm/core/PathWeights.hpp"
#include "mapcomm/core/Quantizer.hpp"
#include "mapcomm/core/Scenario.hpp"

namespace mapcomm {

/// One step as the Actor saw it (a row of steps.csv).
struct StepRecord {
  int step = 0;
  Cell actorPosition;           // p^A_t, where the Actor measured
  Cell goal;                    // p^A_G(t)
  bool informed = false;        // an abstraction was applied this step
  Cell sensorPosition{-1, -1};  // p^S_t of the applied abstraction
  int theta = -1;               // applied template (-1: none)
  int k = 0;                    // compressed cells applied
  long long bits = 0;           // n_t
  std::size_t payloadBytes = 0; // bit-packed payload bytes
  std::size_t serializedBytes = 0;  // serialized sample (CDR), set by the transport; 0 in-process
  double decoderMs = 0.0;       // Actor: own measurement + abstraction fusion + solve
  double encoderMs = 0.0;       // Sensor: selection (filled by the Sensor's side)
  double plannerMs = 0.0;
  double enteredCost = 0.0;     // x_p + a (true x) of the cell entered at the end of the step
};

/// Packet-level problems are values, never exceptions (see Agents.cpp for the checks).
struct Rejection {
  std::string reason;
};

class ActorAgent {
 public:
  /// `codebook` may be null only for Framework::Uninformed. `truth` is the map the Actor's
  /// sensor reads (with noise); it is never used for estimation otherwise.
  /// `decoderFactory` builds the Actor's decoder (default: the exact Kalman decoder).
  ActorAgent(const Scenario& scenario, const GridMap& truth, const Codebook* codebook, Framework framework,
             std::uint64_t seed, const DecoderFactory& decoderFactory = kalmanDecoderFactory());

  bool done() const { return done_; }
  bool reachedGoal() const { return reachedGoal_; }
  int step() const { return step_; }
  Cell position() const { return position_; }
  Cell goal() const { return goal_; }

  PlanPacket beginStep();
  /// Checks and fuses the packet for the current step. On rejection nothing in the estimate
  /// changes. Call after beginStep, before endStep.
  std::optional<Rejection> applyAbstraction(const AbstractionPacket& packet);
  /// The final plan packet (finished = true) to send when done.
  PlanPacket finishedPacket() const;
  StepRecord endStep();

  MapDecoder& decoder() { return *decoder_; }
  const std::vector<int>& traversed() const { return traversed_; }  // every cell entered, in order
  double accumulatedCost() const { return accumulatedCost_; }
  /// Time of pi*_{-1}, the first plan on the prior (made by the constructor), milliseconds.
  double firstPlanMs() const { return firstPlanMs_; }

 private:
  const Scenario& scenario_;
  const GridMap& truth_;
  const Codebook* codebook_;
  Framework framework_;
  Quantizer quantizer_;
  std::unique_ptr<MapDecoder> decoder_;
  IncrementalPlanner planner_;
  std::mt19937_64 noise_;
  std::mt19937_64 targetWalk_;
  int step_ = 0;
  int maxSteps_;
  Cell position_;
  Cell goal_;
  std::vector<int> plan_;                 // pi*_{t-1}
  std::vector<std::uint32_t> newlyApplied_;
  std::vector<char> appliedStep_;         // by abstraction step
  std::vector<int> traversed_;
  double accumulatedCost_ = 0.0;
  double firstPlanMs_ = 0.0;
  bool done_ = false;
  bool reachedGoal_ = false;
  StepRecord current_;
};

class SensorAgent {
 public:
  SensorAgent(const Scenario& scenario, const GridMap& truth, const Codebook& codebook, Framework framework,
              std::uint64_t seed);

  int horizon() const { return scenario_.sensor.horizon; }
  /// Checks a plan packet for step `expectedStep` (order, positions on the map, a 4-connected
  /// path). Returns the problem, or nothing if it is usable.
  std::optional<Rejection> checkPlan(const PlanPacket& plan, std::uint32_t expectedStep) const;
  /// Steps 2 of the loop for plan.step (precondition: checkPlan passed, step < horizon()).
  AbstractionPacket respond(const PlanPacket& plan);

  double lastEncoderMs() const { return lastEncoderMs_; }
  int lastTheta() const { return lastTheta_; }
  const std::vector<double>& lastCosts() const { return lastCosts_; }
  const std::vector<Cell>& positions() const { return positions_; }  // p^S_0 .. p^S_{T^S-1}
  MapEstimator& mirror() { return mirror_; }

 private:
  struct SentAbstraction {
    std::vector<AbstractionRow> rows;
    std::vector<double> values;  // dequantised values as sent
  };
  void applyConfirmed(const std::vector<std::uint32_t>& steps);
  void addActorOverlap(const std::vector<int>& cells);

  const Scenario& scenario_;
  const GridMap& truth_;
  const Codebook& codebook_;
  Framework framework_;
  Quantizer quantizer_;
  MapEstimator mirror_;
  PathConverter pathConverter_;
  SensedMap sensed_;
  std::mt19937_64 noise_;
  std::vector<Cell> positions_;
  std::vector<int> actorReadings_;    // Actor's readings per cell, from its reported positions
  std::vector<int> mirroredReadings_; // of those, how many the mirror holds
  std::map<std::uint32_t, SentAbstraction> sent_;
  double lastEncoderMs_ = 0.0;
  int lastTheta_ = -1;
  std::vector<double> lastCosts_;
};

/// Decodes a packet's payload for a known template count/bit layout: returns theta and the
/// codes, or a rejection (index out of range, length not ceil(n/8) for that template here).
struct DecodedAbstraction {
  int theta = -1;
  std::vector<AbstractionRow> rows;
  std::vector<std::uint32_t> codes;
  long long bits = 0;
};
std::optional<Rejection> decodeAbstraction(const AbstractionPacket& packet, const GridShape& grid,
                                           const Codebook& codebook, Framework framework, const BitParams& bits,
                                           DecodedAbstraction& out);

/// Encodes theta and codes into a packet payload (the inverse of decodeAbstraction).
std::vector<std::uint8_t> encodePayload(int theta, const std::vector<std::uint32_t>& codes, Framework framework,
                                        const BitParams& bits);

}  // namespace mapcomm
