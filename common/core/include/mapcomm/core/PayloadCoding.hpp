#pragma once
// The abstraction payload on the wire (docs/protocol.md, "Abstraction payload"), MSB first,
// zero-padded to whole bytes:
//   ASW only:  Elias-gamma(k), k >= 1 the steps until the next exchange;
//   AS, ASW:   theta in n_a bits (FI sends no index: its template is the full resolution);
//   all:       the quantised values of template theta at the Sensor position, n_m bits each.
// For AS and FI this is exactly the paper's n_t bits.
#include <cstdint>
#include <optional>
#include <vector>

#include "mapcomm/core/Abstraction.hpp"
#include "mapcomm/core/Codebook.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/Messages.hpp"
#include "mapcomm/core/Scenario.hpp"

namespace mapcomm {

struct DecodedAbstraction {
  int theta = -1;
  int interval = 1;  // k: steps until the next exchange (1 but in ASW)
  std::vector<AbstractionRow> rows;
  std::vector<std::uint32_t> codes;
  long long bits = 0;  // n_t, the interval code included
};

/// Decodes a packet's payload for the codebook and bit layout, at the Sensor position
/// `sensorPosition`: returns theta, the interval and the codes, or a rejection (interval missing or
/// zero, index out of range, length not ceil(n/8) for that template here, non-zero padding).
std::optional<Rejection> decodeAbstraction(const AbstractionPacket& packet, const Cell& sensorPosition,
                                           const GridShape& grid, const Codebook& codebook, Framework framework,
                                           const BitParams& bits, DecodedAbstraction& out);

/// Encodes the interval (ASW), theta and the codes into a payload (the inverse of decodeAbstraction).
std::vector<std::uint8_t> encodePayload(int theta, const std::vector<std::uint32_t>& codes, Framework framework,
                                        const BitParams& bits, int interval = 1);

}  // namespace mapcomm
