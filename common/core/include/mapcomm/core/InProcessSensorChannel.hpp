#pragma once
// The link to a Sensor in the same process: every plan goes through its wire coding and the
// Sensor's PlanResponder, as over DDS, and nothing is ever lost, so every exchange is Applied.
#include <cstdint>
#include <map>
#include <optional>
#include <tuple>

#include "mapcomm/core/PlanResponder.hpp"
#include "mapcomm/core/SensorAgent.hpp"
#include "mapcomm/core/SensorChannel.hpp"

namespace mapcomm {

/// Every abstraction a team's Sensors sent in one process, keyed by (sensor, actor, step): what
/// each Sensor's mirror reads the other Sensors' abstractions from (SensorAgent::setPeerAbstractions).
class AbstractionLog {
 public:
  void add(std::uint32_t sensor, std::uint32_t actor, const AbstractionPacket& packet) {
    packets_[{sensor, actor, packet.step}] = packet;
  }
  const AbstractionPacket* find(std::uint32_t sensor, std::uint32_t actor, std::uint32_t step) const {
    const auto it = packets_.find({sensor, actor, step});
    return it == packets_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, AbstractionPacket> packets_;
};

class InProcessSensorChannel : public SensorChannel {
 public:
  /// Sensor `sensorIndex` (the agent `sensor`) for Actor `actor`. Preconditions: `sensor` and
  /// `log` (may be null for a pair) outlive the channel, which records every answer in `log`.
  InProcessSensorChannel(SensorAgent& sensor, std::size_t sensorIndex = 0, std::size_t actor = 0, AbstractionLog* log = nullptr)
      : sensor_(sensor), responder_(sensor, actor), sensorIndex_(sensorIndex), actor_(actor), log_(log) {}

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
  std::size_t sensorIndex_;
  std::size_t actor_;
  AbstractionLog* log_;
};

}  // namespace mapcomm
