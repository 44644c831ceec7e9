#pragma once
// The two robots' per-step logic, independent of any transport.
//
// Where the paper's step lives (Psomiadis et al., Fig. 3: the Actor shares its path pi*, the
// Sensor selects theta* and sends the abstraction; Algorithm 1: the Actor's decoder):
//   1. ActorAgent::beginStep: Algorithm 1 line 1, Measure(L^A_t) at p^A_t (noise V^A), and
//      line 2, Decoder(A^A_t, o^A_t, ...) fusing it; returns the plan packet (p^A_t, pi*_{t-1}):
//      Fig. 3's Actor -> Sensor arrow.
//   2. SensorAgent::respond (each exchange before T^S; none in U): the Sensor moves to p^S_t, senses,
//      runs the same decoder on its mirror (the confirmed abstractions, and Algorithm 1 lines 1-2
//      only for the overlap with the Actor's sensing), selects theta*_t (eq. 11) and returns the
//      bit-packed abstraction packet: Fig. 3's Sensor -> Actor arrow.
//   3. ActorAgent::applyAbstraction: Algorithm 1 line 3, Decoder(A^theta_t, o^theta_t, ...) with
//      V^S + the quantisation variance, after the packet is validated and decoded.
//   4. ActorAgent::endStep: Algorithm 1 line 4, Projection into [0, 1] (the decoder's
//      projectedMean), then the Path Planner replans pi*_t on x_hat_t and the Actor moves one cell.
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
#include "mapcomm/core/PayloadCoding.hpp"
#include "mapcomm/core/PathPlanner.hpp"
#include "mapcomm/core/PathWeights.hpp"
#include "mapcomm/core/PlanCoding.hpp"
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
  int interval = 0;             // steps from this exchange to the next (0: no exchange this step)
  long long bits = 0;           // n_t
  std::size_t packedBytes = 0;  // packed_bytes: the bit-packed abstraction, ceil(n_t / 8), no framing
  std::size_t cdrBytes = 0;     // cdr_bytes: its serialized sample (CDR, encapsulation included)
  double decoderMs = 0.0;       // Actor: own measurement + abstraction fusion + solve
  double encoderMs = 0.0;       // Sensor: selection (filled by the Sensor's side)
  double plannerMs = 0.0;
  double enteredCost = 0.0;     // x_p + a (true x) of the cell entered at the end of the step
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

  /// Measures, and returns the plan for this step (it acknowledges the last abstraction applied).
  PlanPacket beginStep();
  /// Whether this step is an exchange with the Sensor: every step but in ASW, where the last
  /// abstraction named the next exchange's step. Between exchanges nobody sends or waits.
  bool exchangeDue() const { return framework_ != Framework::WireAware || static_cast<std::uint32_t>(step_) == nextExchange_; }
  /// Makes the coming step an exchange (ASW: whatever the last abstraction named), for an Actor
  /// that lost its Sensor and offers it an exchange at every step until it answers again
  /// (docs/protocol.md, "Restart"). Call before beginStep. AS and FI exchange every step anyway.
  void exchangeNow() { nextExchange_ = static_cast<std::uint32_t>(step_); }
  /// The plan's body on the wire, coded against the plan the acknowledged abstraction answered.
  /// Precondition: `plan` came from beginStep() or finishedPacket() of this agent.
  PlanFrame encodePlan(const PlanPacket& plan) const;
  /// Checks and fuses the packet for the current step. On rejection nothing in the estimate
  /// changes. Call after beginStep, before endStep.
  std::optional<Rejection> applyAbstraction(const AbstractionPacket& packet);
  /// The final plan packet (finished = true): the Actor needs no more abstractions.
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
  std::vector<Cell> sensorPositions_;     // p^S_0 .. p^S_{T^S-1} (the Sensor's known path)
  std::vector<Cell> stepPlanPath_;        // the path sent in this step's plan
  std::optional<std::uint32_t> lastApplied_;  // step of the last abstraction applied
  std::vector<Cell> lastAppliedPlanPath_; // the path of the plan that abstraction answered
  std::uint32_t nextExchange_ = 0;        // ASW: the step of the next exchange
  std::vector<Cell> trail_;               // ASW: positions at the steps since the last exchange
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
  /// Decodes a plan frame (against the plans this Sensor answered) and checks it. Ordering is the
  /// caller's: see docs/protocol.md. Returns the problem, or nothing if `out` is usable.
  std::optional<Rejection> decodePlan(const PlanFrame& frame, PlanPacket& out) const;
  /// Step 2 of the loop for plan.step: applies the acknowledged abstraction to the mirror, senses,
  /// selects and encodes. Preconditions: decodePlan accepted `plan`, plan.step < horizon(), and
  /// plan.step == nextExchange() (respond is called once per exchange), or plan.step is after the
  /// last step answered (an Actor that went on without this Sensor: the steps between are sensed,
  /// the unacknowledged abstraction dropped).
  AbstractionPacket respond(const PlanPacket& plan);

  double lastEncoderMs() const { return lastEncoderMs_; }
  int lastTheta() const { return lastTheta_; }
  /// The step of the next plan to answer: the one after the last answered, or in ASW the step
  /// the last abstraction named.
  std::uint32_t nextExchange() const { return nextExchange_; }
  const std::vector<double>& lastCosts() const { return lastCosts_; }
  const std::vector<Cell>& positions() const { return positions_; }  // p^S_0 .. p^S_{T^S-1}
  MapEstimator& mirror() { return mirror_; }

 private:
  struct SentAbstraction {
    std::vector<AbstractionRow> rows;
    std::vector<double> values;  // dequantised values as sent
  };
  void applyAcknowledged(std::uint32_t planStep, const std::optional<std::uint32_t>& ackedStep);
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
  std::map<std::uint32_t, SentAbstraction> sent_;       // sent, not yet acknowledged
  std::map<std::uint32_t, std::vector<Cell>> answeredPaths_;  // plan paths, for delta decoding
  double lastEncoderMs_ = 0.0;
  int lastTheta_ = -1;
  std::optional<std::uint32_t> lastExchange_;  // the step of the last plan answered
  std::uint32_t nextExchange_ = 0;
  std::vector<double> lastCosts_;
};

}  // namespace mapcomm
