#pragma once
// The wire harnesses' common half: the fuzz input is a serialized sample as it arrives from DDS
// (CDR with its 4-byte encapsulation header), deserialized by the type support the sessions
// register (the PubSubType fastddsgen generated, checked: transport/WireTypes.hpp), exactly as a
// DataReader would, then handed to transport::fromWire.
#include <cstdint>
#include <cstring>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "FuzzSupport.hpp"

namespace mapcomm::fuzz {

/// Deserializes `data` into `sample` with PubSubType; false if the CDR is malformed (the reader
/// drops such a sample before the application sees it).
template <typename PubSubType, typename Sample>
bool deserializeSample(const std::uint8_t* data, std::size_t size, Sample& sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  PubSubType type;
  return type.deserialize(&payload, &sample);
}

}  // namespace mapcomm::fuzz
