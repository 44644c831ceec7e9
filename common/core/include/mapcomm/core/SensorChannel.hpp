#pragma once
// The Actor's end of the link to one Sensor, whatever carries it: InProcessSensorChannel in one
// process, the DDS channel of the programs (runtime/), both driven by ActorLoop. A channel moves
// frames and waits; what the frames mean is the agents' (ActorAgent, PlanResponder).
#include <cstddef>
#include <functional>
#include <optional>

#include "mapcomm/core/Messages.hpp"

namespace mapcomm {

/// How an exchange with one Sensor ended.
enum class ExchangeOutcome {
  Applied,  // its abstraction of the plan's step came and was applied
  Silent,   // no abstraction came within the channel's patience: the Sensor is lost
  Stopped,  // the run was asked to stop (SIGINT/SIGTERM) during the wait
};

struct ExchangeResult {
  ExchangeOutcome outcome = ExchangeOutcome::Silent;
  std::size_t cdrBytes = 0;  // Applied: the serialized abstraction sample's size (steps.csv cdr_bytes)
  double encoderMs = 0.0;    // Applied in one process: the Sensor's selection time (over DDS the Sensor records it)
};

class SensorChannel {
 public:
  /// Accepts (std::nullopt) or rejects an abstraction of the plan's step; the channel calls it
  /// only for a well-formed sample of that step that is not the last one applied.
  using Apply = std::function<std::optional<Rejection>(const AbstractionPacket&)>;

  virtual ~SensorChannel() = default;
  /// Sends the plan and waits for the abstraction of its step, until `apply` accepts one.
  virtual ExchangeResult exchange(const PlanFrame& frame, const Apply& apply) = 0;
  /// For a lost Sensor: true if it has shown itself since the last call; else offers it this
  /// plan once, without waiting (an answer shows next step).
  virtual bool probe(const PlanFrame& frame) = 0;
  /// The Actor needs no more abstractions from this Sensor: sends the finished plan, and with
  /// `waitForBye` waits for the Sensor's bye like an exchange (a lost bye changes nothing).
  virtual void farewell(const PlanFrame& finished, bool waitForBye) = 0;
};

}  // namespace mapcomm
