#include "mapcomm/transport/WireCodec.hpp"

#include <stdexcept>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "mapcommPubSubTypes.h"

namespace mapcomm::transport {
namespace {

template <typename PubSubType, typename Sample>
std::size_t cdrSize(const Sample& sample) {
  PubSubType type;
  // The generated API takes void*; serialize() only reads the sample.
  void* data = const_cast<Sample*>(&sample);
  // The exact size of this sample (not the type's maximum, which assumes 100 elements per
  // unbounded sequence), plus the encapsulation header.
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) {
    throw std::runtime_error(std::string("CDR serialization of a ") + type.getName() + " sample failed");
  }
  return payload.length;
}

std::optional<std::string> checkPackedSize(const char* what, std::uint32_t step, std::size_t bytes) {
  if (bytes <= kMaxPackedBytes) return std::nullopt;
  return std::string(what) + " step " + std::to_string(step) + ": " + std::to_string(bytes) +
         " bytes, more than the " + std::to_string(kMaxPackedBytes) + " any sample may carry";
}

}  // namespace

msg::Abstraction toWire(std::uint32_t session, const AbstractionPacket& packet) {
  msg::Abstraction sample;
  sample.session(session);
  sample.step(packet.step);
  sample.payload(packet.payload);
  return sample;
}

std::optional<std::string> fromWire(const msg::Abstraction& sample, std::uint32_t& session, AbstractionPacket& out) {
  session = sample.session();
  out.step = sample.step();
  if (auto problem = checkPackedSize("abstraction", out.step, sample.payload().size())) return problem;
  out.payload = sample.payload();
  return std::nullopt;
}

msg::Plan toWire(std::uint32_t session, const PlanFrame& frame) {
  msg::Plan sample;
  sample.session(session);
  sample.step(frame.step);
  sample.body(frame.body);
  return sample;
}

std::optional<std::string> fromWire(const msg::Plan& sample, std::uint32_t& session, PlanFrame& out) {
  session = sample.session();
  out.step = sample.step();
  if (auto problem = checkPackedSize("plan", out.step, sample.body().size())) return problem;
  out.body = sample.body();
  return std::nullopt;
}

msg::Hello toWire(const HelloInfo& hello) {
  msg::Hello sample;
  sample.nonce(hello.nonce);
  sample.partner_nonce(hello.partnerNonce);
  sample.scenario_hash(hello.scenarioHash);
  sample.seed(hello.seed);
  sample.step(hello.step);
  sample.role(hello.role);
  sample.framework(hello.framework);
  sample.session_name(hello.sessionName);
  sample.scenario_name(hello.scenarioName);
  return sample;
}

std::optional<std::string> fromWire(const msg::Hello& sample, HelloInfo& out) {
  out.nonce = sample.nonce();
  out.partnerNonce = sample.partner_nonce();
  out.scenarioHash = sample.scenario_hash();
  out.seed = sample.seed();
  out.step = sample.step();
  out.role = sample.role();
  out.framework = sample.framework();
  out.sessionName = sample.session_name();
  out.scenarioName = sample.scenario_name();
  if (out.nonce == 0) return std::string("hello: nonce 0 (every run draws a non-zero nonce)");
  if (out.role != "actor" && out.role != "sensor")
    return "hello: unknown role '" + out.role + "' (expected actor or sensor)";
  if (out.framework != "u" && out.framework != "as" && out.framework != "fi" && out.framework != "asw")
    return "hello: unknown framework '" + out.framework + "' (expected u, as, fi or asw)";
  return std::nullopt;
}

std::size_t serializedSize(const msg::Abstraction& sample) { return cdrSize<msg::AbstractionPubSubType>(sample); }
std::size_t serializedSize(const msg::Plan& sample) { return cdrSize<msg::PlanPubSubType>(sample); }
std::size_t serializedSize(const msg::Hello& sample) { return cdrSize<msg::HelloPubSubType>(sample); }

}  // namespace mapcomm::transport
