// The DDS wire types carry the core's messages unchanged, with the sizes docs/protocol.md gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "mapcomm/transport/WireCodec.hpp"
#include "mapcomm/transport/WireTypes.hpp"

using namespace mapcomm;
using namespace mapcomm::transport;

TEST(WireCodecAbstraction, RoundTripCarriesSessionStepAndPayload) {
  AbstractionPacket packet;
  packet.step = 123456;
  packet.payload = {0x12, 0x34, 0xff, 0x00, 0x80};
  std::uint32_t session = 0;
  AbstractionPacket back;
  ASSERT_FALSE(fromWire(toWire(0xdeadbeefu, packet), session, back).has_value());
  EXPECT_EQ(session, 0xdeadbeefu);
  EXPECT_EQ(back.step, packet.step);
  EXPECT_EQ(back.payload, packet.payload);
}

TEST(WireCodecAbstraction, CdrSizeIs16PlusPayload) {
  for (std::size_t n : {0u, 1u, 2u, 3u, 4u, 5u, 20u, 338u, 4000u}) {
    AbstractionPacket packet;
    packet.payload.assign(n, 0xab);
    EXPECT_EQ(serializedSize(toWire(1, packet)), 16 + n) << n;
    EXPECT_EQ(serializedSize(toWire(1, packet)), abstractionCdrBytes(n)) << n;
  }
}

TEST(WireCodecPlan, RoundTripAndCdrSizeIs16PlusBody) {
  for (std::size_t n : {0u, 1u, 3u, 17u, 200u}) {
    PlanFrame frame;
    frame.step = 7;
    frame.body.assign(n, 0x5a);
    const msg::Plan sample = toWire(99, frame);
    EXPECT_EQ(serializedSize(sample), 16 + n) << n;
    std::uint32_t session = 0;
    PlanFrame back;
    ASSERT_FALSE(fromWire(sample, session, back).has_value());
    EXPECT_EQ(session, 99u);
    EXPECT_EQ(back.step, 7u);
    EXPECT_EQ(back.body, frame.body);
  }
}

TEST(WireCodecPlan, OversizedSamplesAreRefusedUnread) {
  PlanFrame frame;
  frame.body.assign(kMaxPackedBytes + 1, 0);
  std::uint32_t session = 0;
  PlanFrame back;
  const auto error = fromWire(toWire(1, frame), session, back);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("more than"), std::string::npos) << *error;
  AbstractionPacket big;
  big.payload.assign(kMaxPackedBytes + 1, 0);
  AbstractionPacket backA;
  EXPECT_TRUE(fromWire(toWire(1, big), session, backA).has_value());
}

TEST(WireCodecHello, RoundTripAndChecks) {
  HelloInfo hello = makeHello("sensor", "mars", 0x1122334455667788ULL, "asw", 42, "pair-a");
  hello.partnerNonce = 9;
  hello.step = 17;
  HelloInfo back;
  ASSERT_FALSE(fromWire(toWire(hello), back).has_value());
  EXPECT_EQ(back, hello);

  msg::Hello bad = toWire(hello);
  bad.role("drone");
  auto error = fromWire(bad, back);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("role 'drone'"), std::string::npos) << *error;
  bad.role("test");  // no test-only role on the network
  error = fromWire(bad, back);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("role 'test'"), std::string::npos) << *error;
  bad = toWire(hello);
  bad.nonce(0);
  EXPECT_TRUE(fromWire(bad, back).has_value());
  bad = toWire(hello);
  bad.framework("AS");
  error = fromWire(bad, back);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("framework 'AS'"), std::string::npos) << *error;
}

// Regression (found by tests/fuzz/wire_*): a sample whose encapsulation header names an unknown
// representation made the generated deserialize() throw Fast CDR's BadParamException, which the
// DataReader does not catch. The checked types the sessions register refuse it as a value.
namespace {

template <typename Type, typename Sample>
bool deserializeBytes(Type& type, const std::vector<std::uint8_t>& bytes, Sample& sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &sample);
}

// Representation 0x0053 (not CDR_BE 0x0000 / CDR_LE 0x0001 / PL_CDR_*), then 12 bytes of a plan.
const std::vector<std::uint8_t> kUnknownEncapsulation = {0x00, 0x53, 0x00, 0x00, 1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0};

}  // namespace

TEST(WireTypes, UnknownEncapsulationIsRefusedNotThrown) {
  msg::Plan plan;
  msg::PlanPubSubType generated;
  EXPECT_THROW(deserializeBytes(generated, kUnknownEncapsulation, plan), eprosima::fastcdr::exception::Exception);
  PlanType planType;
  EXPECT_FALSE(deserializeBytes(planType, kUnknownEncapsulation, plan));
  msg::Abstraction abstraction;
  AbstractionType abstractionType;
  EXPECT_FALSE(deserializeBytes(abstractionType, kUnknownEncapsulation, abstraction));
  msg::Hello hello;
  HelloType helloType;
  EXPECT_FALSE(deserializeBytes(helloType, kUnknownEncapsulation, hello));
}

TEST(WireTypes, CheckedTypesStillReadGoodAndRefuseTruncatedSamples) {
  PlanFrame frame;
  frame.step = 9;
  frame.body = {0xA5, 0x5A};
  msg::Plan sample = toWire(77, frame);
  PlanType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  ASSERT_TRUE(type.serialize(&sample, &payload));
  std::vector<std::uint8_t> bytes(payload.data, payload.data + payload.length);
  msg::Plan back;
  ASSERT_TRUE(deserializeBytes(type, bytes, back));
  EXPECT_EQ(back, sample);
  bytes.resize(bytes.size() - 1);  // the body's last octet missing
  EXPECT_FALSE(deserializeBytes(type, bytes, back));
}
