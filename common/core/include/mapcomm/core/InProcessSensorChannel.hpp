#pragma once
// The link to a Sensor in the same process: every plan goes through its wire coding and the
// Sensor's PlanResponder, as over DDS, and nothing is ever lost, so every exchange is Applied.
#include <optional>

#include "mapcomm/core/PlanResponder.hpp"
#include "mapcomm/core/SensorAgent.hpp"
#include "mapcomm/core/SensorChannel.hpp"

namespace mapcomm {

class InProcessSensorChannel : public SensorChannel {
 public:
  /// Precondition: `sensor` outlives the channel and is driven only through it.
  explicit InProcessSensorChannel(SensorAgent& sensor) : sensor_(sensor), responder_(sensor) {}

  /// Throws std::logic_error if the Sensor or the Actor rejects what the other sent: in one
  /// process that is a bug, not a condition of the link.
  ExchangeResult exchange(const PlanFrame& frame, const Apply& apply) override;
  bool probe(const PlanFrame&) override { return true; }
  void farewell(const PlanFrame& finished, bool waitForBye) override;
  /// The Sensor's template for its next exchange instead of its own choice (SensorAgent::forceTemplate).
  void forceTemplate(std::optional<int> theta) { sensor_.forceTemplate(theta); }

 private:
  SensorAgent& sensor_;
  PlanResponder responder_;
};

}  // namespace mapcomm
