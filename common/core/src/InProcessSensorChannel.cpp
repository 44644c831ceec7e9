#include "mapcomm/core/InProcessSensorChannel.hpp"

#include <stdexcept>

namespace mapcomm {

ExchangeResult InProcessSensorChannel::exchange(const PlanFrame& frame, const Apply& apply) {
  const PlanReply reply = responder_.handle(frame);
  if (reply.kind != PlanReply::Kind::Answer)
    throw std::logic_error("in-process plan rejected: " + (reply.reason.empty() ? std::string("not a new plan") : reply.reason));
  if (log_) log_->add(static_cast<std::uint32_t>(sensorIndex_), static_cast<std::uint32_t>(actor_), reply.packet);
  if (auto problem = apply(reply.packet)) throw std::logic_error("in-process abstraction rejected: " + problem->reason);
  return ExchangeResult{ExchangeOutcome::Applied, abstractionCdrBytes(reply.packet.payload.size()), sensor_.lastEncoderMs()};
}

void InProcessSensorChannel::farewell(const PlanFrame& finished, bool) {
  const PlanReply reply = responder_.handle(finished);
  if (reply.kind != PlanReply::Kind::Bye)
    throw std::logic_error("in-process finished plan not answered with a bye: " + reply.reason);
}

}  // namespace mapcomm
