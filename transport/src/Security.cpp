#include "mapcomm/transport/Security.hpp"

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace mapcomm::transport {

void addSecurityProperties(const SecurityFiles& files, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  auto add = [&properties](const std::string& name, const std::string& value) { properties.emplace_back(name, value); };
  // Fast DDS reads these as URIs: a bare path is not found (the participant is then not created).
  const auto uri = [](const std::string& path) { return "file://" + path; };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identityCa));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", uri(files.privateKey));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.identityCa));
  add("dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace mapcomm::transport
