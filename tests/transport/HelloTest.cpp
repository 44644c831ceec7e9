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
  info.sessionNonce = role == "actor" ? 11u : 22u;
  return info;
}

}  // namespace

TEST(CheckPeer, AcceptsMatchingPeer) {
  EXPECT_EQ(checkPeer(hello("actor"), hello("sensor")), std::nullopt);
  EXPECT_EQ(checkPeer(hello("sensor"), hello("actor")), std::nullopt);
}

TEST(CheckPeer, SeedNameAndNonceAreNotCompared) {
  HelloInfo peer = hello("sensor");
  peer.seed = 99;
  peer.scenarioName = "renamed";
  peer.sessionNonce = 5;
  EXPECT_EQ(checkPeer(hello("actor"), peer), std::nullopt);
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
