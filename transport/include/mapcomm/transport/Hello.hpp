#pragma once
// The start-up handshake between the Actor and the Sensor: who is talking, about which run.
// Each side publishes its HelloInfo (TRANSIENT_LOCAL, so a late joiner still gets it) and refuses
// to exchange data with a peer that runs another scenario or another framework.
#include <cstdint>
#include <optional>
#include <string>

namespace mapcomm::transport {

/// Core-side form of msg::Hello (idl/mapcomm.idl). Plain data, no DDS types.
struct HelloInfo {
  std::string role;                // "actor" or "sensor" ("test" in tests)
  std::string scenarioName;        // informational only, not compared
  std::uint64_t scenarioHash = 0;  // hash of the scenario definition; both sides must agree
  std::string framework;           // "u", "as" or "fi"; both sides must agree
  std::uint32_t seed = 0;          // random seed of the run (reported, not compared)
  std::uint32_t sessionNonce = 0;  // random per process start: tells a restarted peer apart

  bool operator==(const HelloInfo& o) const {
    return role == o.role && scenarioName == o.scenarioName && scenarioHash == o.scenarioHash &&
           framework == o.framework && seed == o.seed && sessionNonce == o.sessionNonce;
  }
  bool operator!=(const HelloInfo& o) const { return !(*this == o); }
};

/// Our hello for a run, with a fresh random session nonce.
HelloInfo makeHello(const std::string& role, const std::string& scenarioName, std::uint64_t scenarioHash,
                    const std::string& framework, std::uint32_t seed);

/// Decides whether `peer` may be talked to. Returns a refusal message naming both values if the
/// scenario hashes differ, the frameworks differ, or both sides claim the same role; nothing if
/// the peer is acceptable.
std::optional<std::string> checkPeer(const HelloInfo& mine, const HelloInfo& peer);

}  // namespace mapcomm::transport
