#pragma once
// Scenario files: YAML parsed into mapcomm::Scenario, with --set overrides, then validated once.
#include <cstdint>
#include <string>
#include <vector>

#include "mapcomm/core/Codebook.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/Scenario.hpp"

namespace mapcomm::io {

struct LoadedScenario {
  Scenario scenario;
  GridMap map;
  std::vector<Codebook> codebooks;  // one per Sensor, in scenario.sensors' order
  const Codebook& codebook(std::size_t sensor = 0) const { return codebooks.at(sensor); }
  /// The first 64 bits of the SHA-256 (io::leading64) of the effective scenario (after
  /// overrides), the map's values and the codebooks' text: both robots compare it in the session
  /// handshake, a resume compares it with the journal's and mapcomm-replay with run.json's.
  std::uint64_t hash = 0;
  /// Wall time of loadScenario as a whole (YAML, map decoding, validation, hash) and of the
  /// hash alone, ms: diagnostics for large maps, logged by the programs.
  double loadMs = 0.0;
  double hashMs = 0.0;
};

/// Loads `path`, applies `overrides` ("dotted.key=value", value in YAML syntax, e.g.
/// "actor.start=[3, 4]"), resolves map.file and templates relative to the scenario's folder,
/// loads the map and codebook and validates everything. Unknown keys, bad types and out-of-range
/// values throw std::invalid_argument naming the file and key.
LoadedScenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// The keys a scenario may contain (dotted), for messages and documentation.
const std::vector<std::string>& scenarioKeys();

}  // namespace mapcomm::io
