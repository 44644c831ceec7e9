#pragma once
// Turns DDS-Security on for one participant: Fast DDS's builtin plugins, fed with the files of
// SecurityFiles.hpp (docs/security.md).
#include "mapcomm/transport/SecurityFiles.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace mapcomm::transport {

/// Adds the participant properties of authentication (builtin.PKI-DH), access control
/// (builtin.Access-Permissions) and cryptography (builtin.AES-GCM-GMAC), with the files as
/// file:// URIs. What is protected is the governance document's business, not this function's.
void addSecurityProperties(const SecurityFiles& files, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace mapcomm::transport
