// Fuzzes the plan sample decoder: CDR -> msg::Plan (read by transport::PlanType, the checked
// generated PubSubType the sessions register, WireTypes.hpp) -> fromWire (WireCodec.hpp).
// Checks on an accepted sample: the body is within kMaxPackedBytes and carried unchanged, and
// toWire gives back the sample.
#include "../WireFuzz.hpp"
#include "mapcomm/transport/WireCodec.hpp"
#include "mapcomm/transport/WireTypes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapcomm::msg::Plan sample;
  if (size > (1u << 16) || !mapcomm::fuzz::deserializeSample<mapcomm::transport::PlanType>(data, size, sample)) return 0;
  std::uint32_t session = 0;
  mapcomm::PlanFrame frame;
  if (mapcomm::transport::fromWire(sample, session, frame)) return 0;  // rejected: fine
  FUZZ_CHECK(frame.body.size() <= mapcomm::transport::kMaxPackedBytes);
  FUZZ_CHECK(session == sample.session() && frame.step == sample.step() && frame.body == sample.body());
  FUZZ_CHECK(mapcomm::transport::toWire(session, frame) == sample);
  FUZZ_CHECK(mapcomm::transport::serializedSize(sample) == 16 + frame.body.size());
  mapcomm::fuzz::markAccepted();
  return 0;
}
