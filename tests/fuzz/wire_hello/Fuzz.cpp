// Fuzzes the hello sample decoder: CDR -> msg::Hello (read by transport::HelloType, the checked
// generated PubSubType the sessions register, WireTypes.hpp) -> fromWire (WireCodec.hpp).
// Checks on an accepted sample: the nonce is non-zero, role and framework are among the allowed
// names, and toWire gives back the sample field by field.
#include "../WireFuzz.hpp"
#include "mapcomm/transport/WireCodec.hpp"
#include "mapcomm/transport/WireTypes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mapcomm::msg::Hello sample;
  if (size > (1u << 16) || !mapcomm::fuzz::deserializeSample<mapcomm::transport::HelloType>(data, size, sample)) return 0;
  mapcomm::transport::HelloInfo hello;
  if (mapcomm::transport::fromWire(sample, hello)) return 0;  // rejected: fine
  FUZZ_CHECK(hello.nonce != 0);
  FUZZ_CHECK(hello.role == "actor" || hello.role == "sensor");
  FUZZ_CHECK(hello.framework == "u" || hello.framework == "as" || hello.framework == "fi" || hello.framework == "asw");
  FUZZ_CHECK(mapcomm::transport::toWire(hello) == sample);
  mapcomm::transport::HelloInfo again;
  FUZZ_CHECK(!mapcomm::transport::fromWire(mapcomm::transport::toWire(hello), again) && again == hello);
  mapcomm::fuzz::markAccepted();
  return 0;
}
