#include "mapcomm/transport/DdsConfig.hpp"

#include <arpa/inet.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#ifndef MAPCOMM_DEFAULT_PROFILE
#error "MAPCOMM_DEFAULT_PROFILE (path of config/dds/loopback.xml) must be defined by the build"
#endif
#ifndef MAPCOMM_INSTALLED_PROFILE
#define MAPCOMM_INSTALLED_PROFILE MAPCOMM_DEFAULT_PROFILE
#endif

namespace mapcomm::transport {
namespace {

bool isReadableFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return false;
  }
  return std::ifstream(path).good();
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

void checkProfile(const std::string& path, const std::string& source) {
  if (path.empty()) {
    throw std::invalid_argument(source + ": empty DDS profile file name");
  }
  if (!isReadableFile(path)) {
    throw std::invalid_argument(source + ": DDS profile file '" + path + "' does not exist or is not a readable file");
  }
}

void checkSecurityDir(const std::string& path, const std::string& source) {
  std::error_code ec;
  if (path.empty()) throw std::invalid_argument(source + ": empty DDS-Security folder name");
  if (!std::filesystem::is_directory(path, ec))
    throw std::invalid_argument(source + ": DDS-Security folder '" + path +
                                "' is not a folder (make one with scripts/make-security DIR)");
}

void checkPeer(const std::string& peer, const std::string& source) {
  in_addr address{};
  // inet_pton accepts only the dotted-quad form a.b.c.d with decimal octets 0..255.
  if (inet_pton(AF_INET, peer.c_str(), &address) != 1) {
    throw std::invalid_argument(source + ": initial peer '" + peer + "' is not an IPv4 address (a.b.c.d)");
  }
}

// An unset or empty variable is "not given".
std::optional<std::string> lookup(const EnvLookup& env, const char* name) {
  std::optional<std::string> value = env(name);
  if (value && value->empty()) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<std::string> processEnvironment(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (value == nullptr) {
    return std::nullopt;
  }
  return std::string(value);
}

std::string defaultProfilePath() {
  const std::string sourceTree = MAPCOMM_DEFAULT_PROFILE;
  if (isReadableFile(sourceTree)) {
    return sourceTree;
  }
  const std::string installed = MAPCOMM_INSTALLED_PROFILE;
  if (isReadableFile(installed)) {
    return installed;
  }
  return sourceTree;
}

int parseDomain(const std::string& text, const std::string& source) {
  const std::string value = trim(text);
  const std::string problem = source + ": DDS domain '" + text + "' is not an integer in 0.." + std::to_string(kMaxDomain);
  if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos || value.size() > 4) {
    throw std::invalid_argument(problem);
  }
  const int domain = std::stoi(value);  // at most 4 digits: cannot overflow
  if (domain > kMaxDomain) {
    throw std::invalid_argument(problem);
  }
  return domain;
}

std::vector<std::string> parsePeers(const std::string& commaSeparated, const std::string& source) {
  std::vector<std::string> peers;
  if (trim(commaSeparated).empty()) {
    return peers;  // explicitly no extra peers
  }
  std::size_t start = 0;
  while (start <= commaSeparated.size()) {
    const std::size_t comma = commaSeparated.find(',', start);
    const std::size_t end = comma == std::string::npos ? commaSeparated.size() : comma;
    const std::string peer = trim(commaSeparated.substr(start, end - start));
    if (peer.empty()) {
      throw std::invalid_argument(source + ": empty entry in the initial peer list '" + commaSeparated + "'");
    }
    checkPeer(peer, source);
    peers.push_back(peer);
    if (comma == std::string::npos) {
      break;
    }
    start = comma + 1;
  }
  return peers;
}

DdsConfig resolveDdsConfig(const DdsOverrides& explicitValues, const EnvLookup& env) {
  DdsConfig config;

  if (explicitValues.domain) {
    config.domain = parseDomain(*explicitValues.domain, kDomainFlag);
  } else if (auto value = lookup(env, kDomainEnv)) {
    config.domain = parseDomain(*value, kDomainEnv);
  }

  if (explicitValues.profileFile) {
    config.profileFile = *explicitValues.profileFile;
    checkProfile(config.profileFile, kProfileFlag);
  } else if (auto value = lookup(env, kProfileEnv)) {
    config.profileFile = *value;
    checkProfile(config.profileFile, kProfileEnv);
  } else {
    config.profileFile = defaultProfilePath();
    checkProfile(config.profileFile, "default DDS profile (set " + std::string(kProfileEnv) + " or " + kProfileFlag + ")");
  }

  if (explicitValues.initialPeers) {
    config.initialPeers = parsePeers(*explicitValues.initialPeers, kPeersFlag);
  } else if (auto value = lookup(env, kPeersEnv)) {
    config.initialPeers = parsePeers(*value, kPeersEnv);
  }
  if (explicitValues.securityDir) {
    config.securityDir = *explicitValues.securityDir;
    checkSecurityDir(config.securityDir, kSecurityFlag);
  } else if (auto value = lookup(env, kSecurityEnv)) {
    config.securityDir = *value;
    checkSecurityDir(config.securityDir, kSecurityEnv);
  }
  if (!explicitValues.sessionName.empty()) config.partition = "mapcomm/" + explicitValues.sessionName;
  return config;
}

void validateDdsConfig(const DdsConfig& config) {
  if (config.domain < 0 || config.domain > kMaxDomain) {
    throw std::invalid_argument("DdsConfig.domain: " + std::to_string(config.domain) + " is not in 0.." +
                                std::to_string(kMaxDomain));
  }
  checkProfile(config.profileFile, "DdsConfig.profileFile");
  for (const std::string& peer : config.initialPeers) {
    checkPeer(peer, "DdsConfig.initialPeers");
  }
  if (!config.securityDir.empty()) checkSecurityDir(config.securityDir, "DdsConfig.securityDir");
}

}  // namespace mapcomm::transport
