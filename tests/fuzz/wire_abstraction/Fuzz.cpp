// Fuzzes the abstraction sample decoder: CDR -> msg::Abstraction (read by
// transport::AbstractionType, the checked generated PubSubType the sessions register,
// WireTypes.hpp) -> fromWire (WireCodec.hpp).
// Checks on an accepted sample: the payload is within kMaxPackedBytes and carried unchanged, and
// toWire gives back the sample.
#include "../WireFuzz.hpp"
#include "mapcomm/transport/WireCodec.hpp"
#include "mapcomm/transport/WireTypes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapcomm::msg::Abstraction sample;
  if (size > (1u << 16) || !mapcomm::fuzz::deserializeSample<mapcomm::transport::AbstractionType>(data, size, sample))
    return 0;
  std::uint32_t session = 0;
  mapcomm::AbstractionPacket packet;
  if (mapcomm::transport::fromWire(sample, session, packet)) return 0;  // rejected: fine
  FUZZ_CHECK(packet.payload.size() <= mapcomm::transport::kMaxPackedBytes);
  FUZZ_CHECK(session == sample.session() && packet.step == sample.step() && packet.payload == sample.payload());
  FUZZ_CHECK(mapcomm::transport::toWire(session, packet) == sample);
  FUZZ_CHECK(mapcomm::transport::serializedSize(sample) == 16 + packet.payload.size());
  mapcomm::fuzz::markAccepted();
  return 0;
}
