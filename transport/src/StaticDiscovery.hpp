#pragma once
// Static endpoint discovery (a participant profile with <EDP>STATIC</EDP>, config/dds/README.md).
//
// With it no SEDP message is ever sent: each participant learns its peer's endpoints from a
// description instead of announcing its own. DdsSession writes that description itself, for every
// role, from the same topic profiles it creates its own endpoints with, so the Actor and the
// Sensor describe each other exactly as they are (when both load the same profile file, which
// mapcomm-run and the compose demo do). Fast DDS finds a described endpoint of a remote
// participant by the participant's name ("mapcomm_<role>") and the endpoint's userDefinedID, which
// the participant announces in its SPDP message.
#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "mapcomm/transport/DdsSession.hpp"

namespace mapcomm::transport {

/// One endpoint as the static description gives it to the peers.
struct StaticEndpoint {
  Role role;
  std::string participantName;  // "mapcomm_actor", "mapcomm_sensor", ...
  Topic topic;
  bool writer = false;
  std::string typeName;  // the registered type, e.g. "mapcomm::msg::Abstraction"
  eprosima::fastdds::dds::ReliabilityQosPolicyKind reliability = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  eprosima::fastdds::dds::DurabilityQosPolicyKind durability = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
};

/// True if the participant QoS asks for static endpoint discovery.
bool usesStaticDiscovery(const eprosima::fastdds::dds::DomainParticipantQos& qos);

/// The userDefinedID of `role`'s endpoint of `topic` (writer or reader): > 0, and unique across
/// roles (Fast DDS requires ids unique in the whole description). The payload benchmark maps ids
/// back to topics with the same formula (bench/payload/payload_report.py).
std::uint16_t staticEndpointId(Role role, Topic topic, bool writer);

/// Fast DDS's static discovery document (<staticdiscovery>) for `endpoints`, all in `partition`
/// ("" = the default partition). Partition names are XML-escaped.
std::string staticDiscoveryXml(const std::vector<StaticEndpoint>& endpoints, const std::string& partition);

/// Gives the participant QoS the document (as a data:// URI) and the short form of the
/// announced endpoint properties ("v1_Reduced": about 20 bytes per endpoint in each SPDP message).
void useStaticDiscovery(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& xml);

}  // namespace mapcomm::transport
