#include "mapcomm/transport/Hello.hpp"

#include <random>
#include <sstream>

namespace mapcomm::transport {

HelloInfo makeHello(const std::string& role, const std::string& scenarioName, std::uint64_t scenarioHash,
                    const std::string& framework, std::uint32_t seed) {
  return HelloInfo{role, scenarioName, scenarioHash, framework, seed, std::random_device{}()};
}

std::optional<std::string> checkPeer(const HelloInfo& mine, const HelloInfo& peer) {
  if (peer.scenarioHash != mine.scenarioHash) {
    std::ostringstream text;
    text << "refusing peer '" << peer.role << "': scenario differs (peer scenario '" << peer.scenarioName
         << "' hash 0x" << std::hex << peer.scenarioHash << ", mine '" << mine.scenarioName << "' hash 0x"
         << mine.scenarioHash << ")";
    return text.str();
  }
  if (peer.framework != mine.framework) {
    return "refusing peer '" + peer.role + "': framework differs (peer '" + peer.framework + "', mine '" +
           mine.framework + "')";
  }
  if (peer.role == mine.role) {
    return "refusing peer: it has my role '" + mine.role + "' (two " + mine.role + "s on one domain?)";
  }
  return std::nullopt;
}

}  // namespace mapcomm::transport
