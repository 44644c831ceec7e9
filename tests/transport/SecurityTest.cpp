// The participant properties that turn DDS-Security on (Security.hpp).
#include <gtest/gtest.h>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <map>

#include "mapcomm/transport/Security.hpp"

using namespace mapcomm::transport;

TEST(Security, PropertiesNameTheBuiltinPluginsAndTheFilesAsFileUris) {
  SecurityFiles files;
  files.identityCa = "/s/ca.pem";
  files.certificate = "/s/actor.pem";
  files.privateKey = "/s/actor.key";
  files.governance = "/s/governance.p7s";
  files.permissions = "/s/permissions-actor.p7s";
  eprosima::fastdds::dds::DomainParticipantQos qos;
  addSecurityProperties(files, qos);
  std::map<std::string, std::string> got;
  for (const auto& p : qos.properties().properties())  // the default QoS has properties of its own
    if (p.name().rfind("dds.sec.", 0) == 0) got[p.name()] = p.value();
  const std::map<std::string, std::string> expected{
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", "file:///s/ca.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", "file:///s/actor.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", "file:///s/actor.key"},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", "file:///s/ca.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", "file:///s/governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", "file:///s/permissions-actor.p7s"},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  EXPECT_EQ(got, expected);
}
