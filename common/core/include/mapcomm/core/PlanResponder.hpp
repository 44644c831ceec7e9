#pragma once
// The Sensor's side of its exchanges with one Actor (docs/protocol.md, "Steps, acknowledgement,
// resends"): every plan that arrives, over DDS, from a journal or in one process, goes through
// handle(), which says what to do with it. Only a new plan reaches SensorAgent::respond, so a
// resent plan never re-encodes and the mirror counts only acknowledged abstractions.
#include <cstdint>
#include <optional>
#include <string>

#include "mapcomm/core/Messages.hpp"
#include "mapcomm/core/SensorAgent.hpp"

namespace mapcomm {

struct PlanReply {
  enum class Kind {
    Answer,  // a new plan: `packet` is its abstraction (send it, after making it durable)
    Resend,  // a resent plan of the step last answered: send `packet`, the stored abstraction, again
    Bye,     // the Actor's finished plan: send `packet`, the empty "bye"
    Ignore,  // a plan after the finished one: nothing to send
    Reject,  // malformed, stale or beyond the horizon: `reason` says why; nothing changed
    Wait,    // a new plan listing another Sensor's abstraction this side lacks (`missing`): answer
             // it once that abstraction is here (the Actor resends the plan meanwhile)
  };
  Kind kind = Kind::Ignore;
  AbstractionPacket packet;
  std::string reason;      // Reject: "a plan for the past step 7 (expected 9)", ...
  bool decoded = false;    // the frame decoded as a plan (every kind but a malformed Reject)
  bool firstBye = false;   // Bye: the first finished plan (later ones are its resends)
  bool joined = false;     // Answer: the Actor went on without this Sensor; answered from its step
  std::uint32_t expected = 0;  // Answer, Reject: the step this Sensor expected
  AppliedAbstraction missing;  // Wait
};

class PlanResponder {
 public:
  /// The exchanges of `sensor` with Actor `actor`. Precondition: `sensor` outlives the responder
  /// and is driven for this Actor only through it.
  explicit PlanResponder(SensorAgent& sensor, std::size_t actor = 0) : sensor_(sensor), actor_(actor) {}

  /// Decodes and classifies one plan frame; answers a new plan through SensorAgent::respond.
  PlanReply handle(const PlanFrame& frame);

  /// The last abstraction sent and not yet acknowledged by a later plan (the backstop resends it).
  const std::optional<AbstractionPacket>& unacknowledged() const { return answered_; }
  /// The Actor's finished plan has come: the exchanges are over.
  bool actorFinished() const { return actorFinished_; }

 private:
  SensorAgent& sensor_;
  std::size_t actor_;
  std::optional<AbstractionPacket> answered_;
  bool actorFinished_ = false;
};

}  // namespace mapcomm
