// The DDS wire types carry the core's messages unchanged, with the sizes docs/protocol.md gives.
#include <gtest/gtest.h>

#include "mapcomm/transport/WireCodec.hpp"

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
  bad = toWire(hello);
  bad.nonce(0);
  EXPECT_TRUE(fromWire(bad, back).has_value());
  bad = toWire(hello);
  bad.framework("AS");
  error = fromWire(bad, back);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("framework 'AS'"), std::string::npos) << *error;
}
