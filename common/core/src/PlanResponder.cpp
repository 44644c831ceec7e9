#include "mapcomm/core/PlanResponder.hpp"

namespace mapcomm {
namespace {

// A plan after our last abstraction that does not acknowledge it: the Actor went on without it
// (we were silent or gone), so the next exchange that abstraction named (ASW) does not hold.
bool skippedOurLast(const std::optional<AbstractionPacket>& last, const PlanPacket& plan) {
  return last && plan.step > last->step && plan.ackedStep != last->step;
}

}  // namespace

PlanReply PlanResponder::handle(const PlanFrame& frame) {
  PlanReply reply;
  PlanPacket plan;
  if (auto problem = sensor_.decodePlan(frame, plan, actor_)) {
    reply.kind = PlanReply::Kind::Reject;
    reply.reason = "a plan: " + problem->reason;
    return reply;
  }
  reply.decoded = true;
  if (plan.finished) {
    reply.kind = PlanReply::Kind::Bye;
    reply.packet = AbstractionPacket{plan.step, {}};
    reply.firstBye = !actorFinished_;
    actorFinished_ = true;
    answered_.reset();
    return reply;
  }
  if (actorFinished_) return reply;  // Ignore
  if (answered_ && plan.step == answered_->step) {  // our abstraction was lost: the same again
    reply.kind = PlanReply::Kind::Resend;
    reply.packet = *answered_;
    return reply;
  }
  reply.expected = sensor_.nextExchange(actor_);
  const std::uint32_t horizon = static_cast<std::uint32_t>(sensor_.horizon());
  if (plan.step < reply.expected && !skippedOurLast(answered_, plan)) {
    reply.kind = PlanReply::Kind::Reject;
    reply.reason = "a plan for the past step " + std::to_string(plan.step) + " (expected " + std::to_string(reply.expected) + ")";
    return reply;
  }
  if (plan.step >= horizon) {
    reply.kind = PlanReply::Kind::Reject;
    reply.reason = "a plan for step " + std::to_string(plan.step) + ": beyond the horizon " + std::to_string(horizon);
    return reply;
  }
  if (const std::optional<AppliedAbstraction> missing = sensor_.missingPeerAbstraction(plan, actor_)) {
    reply.kind = PlanReply::Kind::Wait;
    reply.missing = *missing;
    return reply;
  }
  reply.kind = PlanReply::Kind::Answer;
  reply.joined = plan.step != reply.expected;
  reply.packet = sensor_.respond(plan, actor_);
  answered_ = reply.packet;
  return reply;
}

}  // namespace mapcomm
