// Fuzzes decodeAbstraction (common/core/PayloadCoding.hpp), the Actor's decoder of the abstraction
// payload, against the 7 x 7 codebook of scenarios/templates (10 templates, n_a = 4, n_m = 12) on
// a 20 x 24 grid, so that windows clipped at every edge are reached.
// Input: byte 0 = framework (even: AS, odd: FI), byte 1 = sensor row, byte 2 = sensor column
// (taken modulo 22 and 26: a few positions are off the grid), then the payload.
// Checks on an accepted payload: theta is in the codebook (the full-resolution one in FI), one
// n_m-bit code per abstraction row, the payload has exactly ceil(n / 8) bytes, and re-encoding
// theta and the codes gives the same payload except for the padding bits.
#include <cstdint>
#include <vector>

#include "../FuzzSupport.hpp"
#include "mapcomm/core/PayloadCoding.hpp"
#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/Codebook.hpp"

namespace {

const mapcomm::GridShape kGrid{20, 24};
const mapcomm::BitParams kBits{12, 4};

const mapcomm::Codebook& codebook() {
  static const mapcomm::Codebook book =
      mapcomm::Codebook::load(MAPCOMM_SOURCE_DIR "/scenarios/templates/sensor7x7-10.txt");
  return book;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const mapcomm::Framework framework =
      data[0] % 2 == 0 ? mapcomm::Framework::AbstractionSelection : mapcomm::Framework::FullInformation;
  const mapcomm::Cell sensor{data[1] % (kGrid.rows + 2), data[2] % (kGrid.cols + 2)};
  mapcomm::AbstractionPacket packet;
  packet.step = 7;
  packet.payload.assign(data + 3, data + size);
  mapcomm::DecodedAbstraction decoded;
  if (mapcomm::decodeAbstraction(packet, sensor, kGrid, codebook(), framework, kBits, decoded)) return 0;

  FUZZ_CHECK(kGrid.contains(sensor));
  FUZZ_CHECK(decoded.theta >= 0 && decoded.theta < codebook().size());
  if (framework == mapcomm::Framework::FullInformation) FUZZ_CHECK(decoded.theta == codebook().fullResolutionIndex());
  FUZZ_CHECK(decoded.codes.size() == decoded.rows.size());
  for (const std::uint32_t code : decoded.codes) FUZZ_CHECK(code < (1u << kBits.value));
  for (const auto& row : decoded.rows)
    for (const int cell : row.cells) FUZZ_CHECK(cell >= 0 && cell < kGrid.cellCount());
  const long long expectedBits = static_cast<long long>(decoded.rows.size()) * kBits.value +
                                 (framework == mapcomm::Framework::FullInformation ? 0 : kBits.index);
  FUZZ_CHECK(decoded.bits == expectedBits);
  FUZZ_CHECK(packet.payload.size() == mapcomm::bytesForBits(expectedBits));

  const std::vector<std::uint8_t> again = mapcomm::encodePayload(decoded.theta, decoded.codes, framework, kBits);
  FUZZ_CHECK(again.size() == packet.payload.size());
  const int padding = static_cast<int>(8 * again.size() - expectedBits);
  for (std::size_t i = 0; i + 1 < again.size(); ++i) FUZZ_CHECK(again[i] == packet.payload[i]);
  const std::uint8_t mask = static_cast<std::uint8_t>(0xFFu << padding);
  FUZZ_CHECK((again.back() & mask) == (packet.payload.back() & mask));
  mapcomm::fuzz::markAccepted();
  return 0;
}
