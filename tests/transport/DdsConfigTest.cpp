#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "mapcomm/transport/DdsConfig.hpp"

using namespace mapcomm::transport;

namespace {

const std::string kConfigDir = std::string(MAPCOMM_SOURCE_DIR) + "/config/dds/";

// A fake environment, so that tests neither depend on nor change the process environment.
EnvLookup fakeEnv(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

// Runs `f`, expects std::invalid_argument whose message contains `needle`.
template <typename F>
void expectInvalid(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(DdsConfig, DefaultsAreDomainZeroLoopbackProfileNoPeers) {
  const DdsConfig config = resolveDdsConfig({}, fakeEnv({}));
  EXPECT_EQ(config.domain, 0);
  EXPECT_EQ(config.profileFile, kConfigDir + "loopback.xml");
  EXPECT_EQ(config.profileFile, defaultProfilePath());
  EXPECT_TRUE(config.initialPeers.empty());
}

TEST(DdsConfig, EnvironmentOverridesDefaults) {
  const DdsConfig config = resolveDdsConfig(
      {}, fakeEnv({{kDomainEnv, "17"}, {kProfileEnv, kConfigDir + "shm.xml"}, {kPeersEnv, "127.0.0.2, 127.0.0.3"}}));
  EXPECT_EQ(config.domain, 17);
  EXPECT_EQ(config.profileFile, kConfigDir + "shm.xml");
  EXPECT_EQ(config.initialPeers, (std::vector<std::string>{"127.0.0.2", "127.0.0.3"}));
}

TEST(DdsConfig, ExplicitValuesOverrideEnvironment) {
  DdsOverrides overrides;
  overrides.domain = "232";
  overrides.profileFile = kConfigDir + "two-host.xml";
  overrides.initialPeers = "10.0.0.7";
  const DdsConfig config = resolveDdsConfig(
      overrides, fakeEnv({{kDomainEnv, "17"}, {kProfileEnv, kConfigDir + "shm.xml"}, {kPeersEnv, "127.0.0.2"}}));
  EXPECT_EQ(config.domain, 232);
  EXPECT_EQ(config.profileFile, kConfigDir + "two-host.xml");
  EXPECT_EQ(config.initialPeers, (std::vector<std::string>{"10.0.0.7"}));
}

TEST(DdsConfig, ExplicitEmptyPeerListMeansNoPeers) {
  DdsOverrides overrides;
  overrides.initialPeers = "";
  EXPECT_TRUE(resolveDdsConfig(overrides, fakeEnv({{kPeersEnv, "127.0.0.2"}})).initialPeers.empty());
}

TEST(DdsConfig, EmptyEnvironmentVariableCountsAsUnset) {
  const DdsConfig config = resolveDdsConfig({}, fakeEnv({{kDomainEnv, ""}, {kProfileEnv, ""}, {kPeersEnv, ""}}));
  EXPECT_EQ(config.domain, 0);
  EXPECT_EQ(config.profileFile, defaultProfilePath());
}

TEST(DdsConfig, BadDomainNamesItsSource) {
  for (const char* bad : {"233", "-1", "abc", "1.5", " ", "99999999999"}) {
    SCOPED_TRACE(bad);
    DdsOverrides overrides;
    overrides.domain = bad;
    expectInvalid([&] { resolveDdsConfig(overrides, fakeEnv({})); }, kDomainFlag);
    expectInvalid([&] { resolveDdsConfig({}, fakeEnv({{kDomainEnv, bad}})); }, kDomainEnv);
  }
  EXPECT_EQ(parseDomain(" 5 ", "x"), 5);
}

TEST(DdsConfig, MissingProfileNamesItsSource) {
  const std::string missing = kConfigDir + "no-such-profile.xml";
  DdsOverrides overrides;
  overrides.profileFile = missing;
  expectInvalid([&] { resolveDdsConfig(overrides, fakeEnv({})); }, kProfileFlag);
  expectInvalid([&] { resolveDdsConfig({}, fakeEnv({{kProfileEnv, missing}})); }, kProfileEnv);
  overrides.profileFile = kConfigDir;  // a directory is not a profile file
  expectInvalid([&] { resolveDdsConfig(overrides, fakeEnv({})); }, "does not exist or is not a readable file");
}

TEST(DdsConfig, BadPeerNamesItsSource) {
  for (const char* bad : {"localhost", "127.0.0", "256.1.1.1", "::1", "127.0.0.1,", "127.0.0.1,,127.0.0.2",
                          "127.0.0.1:7400"}) {
    SCOPED_TRACE(bad);
    DdsOverrides overrides;
    overrides.initialPeers = bad;
    expectInvalid([&] { resolveDdsConfig(overrides, fakeEnv({})); }, kPeersFlag);
    expectInvalid([&] { resolveDdsConfig({}, fakeEnv({{kPeersEnv, bad}})); }, kPeersEnv);
  }
}

TEST(DdsConfig, ValidateHandBuiltConfig) {
  DdsConfig config;
  config.profileFile = defaultProfilePath();
  EXPECT_NO_THROW(validateDdsConfig(config));
  config.domain = 233;
  expectInvalid([&] { validateDdsConfig(config); }, "DdsConfig.domain");
  config.domain = 0;
  config.initialPeers = {"127.0.0.1", "nope"};
  expectInvalid([&] { validateDdsConfig(config); }, "nope");
  config.initialPeers.clear();
  config.profileFile = "";
  expectInvalid([&] { validateDdsConfig(config); }, "DdsConfig.profileFile");
}

TEST(DdsConfig, SecurityFolderFromFlagOrEnvironmentElseOff) {
  EXPECT_TRUE(resolveDdsConfig({}, fakeEnv({})).securityDir.empty());
  EXPECT_TRUE(resolveDdsConfig({}, fakeEnv({{kSecurityEnv, ""}})).securityDir.empty());
  EXPECT_EQ(resolveDdsConfig({}, fakeEnv({{kSecurityEnv, kConfigDir}})).securityDir, kConfigDir);
  DdsOverrides overrides;
  overrides.securityDir = std::string(MAPCOMM_SOURCE_DIR) + "/scripts";
  EXPECT_EQ(resolveDdsConfig(overrides, fakeEnv({{kSecurityEnv, kConfigDir}})).securityDir, *overrides.securityDir);
}

TEST(DdsConfig, SecurityFolderThatIsNoFolderNamesItsSource) {
  DdsOverrides overrides;
  overrides.securityDir = kConfigDir + "loopback.xml";
  expectInvalid([&] { resolveDdsConfig(overrides, fakeEnv({})); }, std::string(kSecurityFlag) + ": DDS-Security folder");
  expectInvalid([&] { resolveDdsConfig({}, fakeEnv({{kSecurityEnv, "/nonexistent/sec"}})); },
                std::string(kSecurityEnv) + ": DDS-Security folder '/nonexistent/sec' is not a folder");
}
