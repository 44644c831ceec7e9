#include <gtest/gtest.h>

#include "mapcomm/transport/Hello.hpp"

using mapcomm::transport::checkPeer;
using mapcomm::transport::HelloInfo;

namespace {

HelloInfo hello(const std::string& role) {
  HelloInfo info;
  info.role = role;
  info.scenarioName = "scenario1";
  info.scenarioHash = 0x1234abcdULL;
  info.framework = "as";
  info.seed = 7;
  info.nonce = role == "actor" ? 11u : 22u;
  return info;
}

}  // namespace

TEST(CheckPeer, AcceptsMatchingPeer) {
  EXPECT_EQ(checkPeer(hello("actor"), hello("sensor")), std::nullopt);
  EXPECT_EQ(checkPeer(hello("sensor"), hello("actor")), std::nullopt);
}

TEST(CheckPeer, NameNonceAndStepAreNotCompared) {
  HelloInfo peer = hello("sensor");
  peer.scenarioName = "renamed";
  peer.nonce = 5;
  peer.partnerNonce = 11;
  peer.step = 3;
  EXPECT_EQ(checkPeer(hello("actor"), peer), std::nullopt);
}

TEST(CheckPeer, RefusesOtherSeedOrSessionNamingBoth) {
  HelloInfo peer = hello("sensor");
  peer.seed = 99;
  auto refusal = checkPeer(hello("actor"), peer);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("seed differs (peer 99, mine 7)"), std::string::npos) << *refusal;
  peer = hello("sensor");
  peer.sessionName = "pair-b";
  refusal = checkPeer(hello("actor"), peer);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("'pair-b'"), std::string::npos) << *refusal;
}

TEST(SessionId, DependsOnBothNoncesAndIsNeverZero) {
  using mapcomm::transport::sessionId;
  EXPECT_NE(sessionId(1, 2), sessionId(2, 1));
  EXPECT_NE(sessionId(1, 2), sessionId(1, 3));
  EXPECT_EQ(sessionId(1, 2), sessionId(1, 2));
  for (std::uint32_t a = 0; a < 200; ++a)
    for (std::uint32_t b = 0; b < 200; ++b) ASSERT_NE(sessionId(a, b), 0u);
}

TEST(MakeHello, DrawsANonZeroNoncePerRun) {
  const HelloInfo a = mapcomm::transport::makeHello("actor", "s", 1, "as", 1);
  const HelloInfo b = mapcomm::transport::makeHello("actor", "s", 1, "as", 1);
  EXPECT_NE(a.nonce, 0u);
  EXPECT_NE(a.nonce, b.nonce);  // 1 in 2^32 to fail
  EXPECT_EQ(a.partnerNonce, 0u);
}

TEST(CheckPeer, RefusesOtherScenarioNamingBothHashes) {
  HelloInfo peer = hello("sensor");
  peer.scenarioHash = 0xfeedULL;
  peer.scenarioName = "scenario2";
  const auto refusal = checkPeer(hello("actor"), peer);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("scenario"), std::string::npos) << *refusal;
  EXPECT_NE(refusal->find("feed"), std::string::npos) << *refusal;
  EXPECT_NE(refusal->find("1234abcd"), std::string::npos) << *refusal;
  EXPECT_NE(refusal->find("scenario2"), std::string::npos) << *refusal;
}

TEST(CheckPeer, RefusesOtherFrameworkNamingBoth) {
  HelloInfo peer = hello("sensor");
  peer.framework = "fi";
  const auto refusal = checkPeer(hello("actor"), peer);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("framework"), std::string::npos) << *refusal;
  EXPECT_NE(refusal->find("'fi'"), std::string::npos) << *refusal;
  EXPECT_NE(refusal->find("'as'"), std::string::npos) << *refusal;
}

TEST(CheckPeer, RefusesSameRole) {
  const auto refusal = checkPeer(hello("actor"), hello("actor"));
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("actor"), std::string::npos) << *refusal;
}
