#include "StaticDiscovery.hpp"

#include <map>
#include <sstream>

#include "DdsSessionImpl.hpp"
#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::transport {

namespace fdds = eprosima::fastdds::dds;

namespace {

const char* reliabilityName(fdds::ReliabilityQosPolicyKind kind) {
  return kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE_RELIABILITY_QOS" : "BEST_EFFORT_RELIABILITY_QOS";
}

const char* durabilityName(fdds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case fdds::VOLATILE_DURABILITY_QOS: return "VOLATILE_DURABILITY_QOS";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL_DURABILITY_QOS";
    case fdds::TRANSIENT_DURABILITY_QOS: return "TRANSIENT_DURABILITY_QOS";
    case fdds::PERSISTENT_DURABILITY_QOS: return "PERSISTENT_DURABILITY_QOS";
  }
  return "VOLATILE_DURABILITY_QOS";
}

}  // namespace

bool usesStaticDiscovery(const fdds::DomainParticipantQos& qos) {
  return qos.wire_protocol().builtin.discovery_config.use_STATIC_EndpointDiscoveryProtocol;
}

std::uint16_t staticEndpointId(Role role, Topic topic, bool writer) {
  return static_cast<std::uint16_t>(1 + 8 * static_cast<int>(role) + 2 * topicIndex(topic) + (writer ? 0 : 1));
}

std::string staticDiscoveryXml(const std::vector<StaticEndpoint>& endpoints, const std::string& partition) {
  std::map<std::string, std::vector<const StaticEndpoint*>> byParticipant;
  for (const StaticEndpoint& e : endpoints) byParticipant[e.participantName].push_back(&e);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"utf-8\"?><staticdiscovery>";
  for (const auto& [name, list] : byParticipant) {
    xml << "<participant><name>" << escapeMarkup(name) << "</name>";
    for (const StaticEndpoint* e : list) {
      const char* tag = e->writer ? "writer" : "reader";
      xml << '<' << tag << "><userId>" << staticEndpointId(e->role, e->topic, e->writer) << "</userId>"
          << "<topicName>" << topicName(e->topic) << "</topicName>"
          << "<topicDataType>" << escapeMarkup(e->typeName) << "</topicDataType>"
          << "<topicKind>NO_KEY</topicKind>"
          << "<reliabilityQos>" << reliabilityName(e->reliability) << "</reliabilityQos>"
          << "<durabilityQos>" << durabilityName(e->durability) << "</durabilityQos>";
      if (!partition.empty()) xml << "<partitionQos>" << escapeMarkup(partition) << "</partitionQos>";
      xml << "</" << tag << '>';
    }
    xml << "</participant>";
  }
  xml << "</staticdiscovery>";
  return xml.str();
}

void useStaticDiscovery(fdds::DomainParticipantQos& qos, const std::string& xml) {
  qos.wire_protocol().builtin.discovery_config.static_edp_xml_config(("data://" + xml).c_str());
  auto& properties = qos.properties().properties();
  for (auto& property : properties) {
    if (property.name() == "dds.discovery.static_edp.exchange_format") {
      property.value() = "v1_Reduced";
      return;
    }
  }
  properties.emplace_back("dds.discovery.static_edp.exchange_format", "v1_Reduced");
}

}  // namespace mapcomm::transport
