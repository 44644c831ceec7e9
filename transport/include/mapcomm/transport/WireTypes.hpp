#pragma once
// The DDS type supports the sessions register (DdsSession.cpp): the PubSubTypes fastddsgen
// generates from idl/mapcomm.idl, with a deserialize() that refuses malformed CDR as a value.
//
// Why: the generated deserialize() (fastddsgen 2.3) catches only Fast CDR's
// NotEnoughMemoryException. A sample whose encapsulation header (its first two bytes) names an
// unknown representation makes Fast CDR throw BadParamException, which Fast DDS 2.9 does not catch
// in take(): one such sample from any participant on the domain would end the program
// (found by tests/fuzz/wire_*). Returning false instead makes the reader drop the sample, as it
// does for a truncated one.
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "mapcommPubSubTypes.h"

namespace mapcomm::transport {

template <typename Generated>
class CheckedPubSubType : public Generated {
 public:
  /// False (the sample is dropped) for any CDR the type cannot be read from; never throws.
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

using AbstractionType = CheckedPubSubType<msg::AbstractionPubSubType>;
using PlanType = CheckedPubSubType<msg::PlanPubSubType>;
using HelloType = CheckedPubSubType<msg::HelloPubSubType>;

}  // namespace mapcomm::transport
