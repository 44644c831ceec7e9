#pragma once
// The Sensor's per-step logic, independent of any transport: step 2 of the loop described in
// ActorAgent.hpp (Fig. 3's Sensor -> Actor arrow).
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
  /// Makes the next respond() send template `theta` instead of the encoder's choice, once; off
  /// (std::nullopt) by default, so runs are the framework's own. For experiments on template
  /// policies (the Python module's Mission.step(template=i)). The selection still runs, so
  /// lastCosts() are that exchange's J(theta); in ASW the interval stays the one the encoder
  /// chose for its own theta. Throws std::invalid_argument in FI (no template index on the wire)
  /// and std::out_of_range if `theta` is not an index of the codebook.
  void forceTemplate(std::optional<int> theta);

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
  std::optional<int> forcedTheta_;  // forceTemplate: the next respond's template
  std::optional<std::uint32_t> lastExchange_;  // the step of the last plan answered
  std::uint32_t nextExchange_ = 0;
  std::vector<double> lastCosts_;
};

}  // namespace mapcomm
