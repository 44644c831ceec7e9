#include "mapcomm/core/PayloadCoding.hpp"

#include <string>

#include "mapcomm/core/BitPacking.hpp"

namespace mapcomm {

std::vector<std::uint8_t> encodePayload(int theta, const std::vector<std::uint32_t>& codes, Framework framework,
                                        const BitParams& bits, int interval) {
  BitWriter writer;
  if (framework == Framework::WireAware) writer.writeGamma(static_cast<std::uint32_t>(interval));
  if (sendsTemplateIndex(framework)) writer.write(static_cast<std::uint32_t>(theta), bits.index);
  for (std::uint32_t code : codes) writer.write(code, bits.value);
  return writer.bytes();
}

std::optional<Rejection> decodeAbstraction(const AbstractionPacket& packet, const Cell& sensorPosition,
                                           const GridShape& grid, const Codebook& codebook, Framework framework,
                                           const BitParams& bits, DecodedAbstraction& out) {
  if (!grid.contains(sensorPosition)) return Rejection{"sensor position " + toString(sensorPosition) + " is off the map"};
  BitReader reader(packet.payload);
  std::uint32_t interval = 1, theta = 0;
  long long headerBits = 0;
  if (framework == Framework::WireAware) {
    if (!reader.readGamma(interval))
      return Rejection{"payload of " + std::to_string(packet.payload.size()) + " bytes has no interval"};
    headerBits += gammaBits(interval);
  }
  if (!sendsTemplateIndex(framework)) {
    theta = static_cast<std::uint32_t>(codebook.fullResolutionIndex());
  } else if (!reader.read(bits.index, theta)) {
    return Rejection{"payload of " + std::to_string(packet.payload.size()) + " bytes has no template index"};
  } else {
    headerBits += bits.index;
  }
  if (theta >= static_cast<std::uint32_t>(codebook.size()))
    return Rejection{"template index " + std::to_string(theta) + " out of range (codebook has " +
                     std::to_string(codebook.size()) + ")"};
  std::vector<AbstractionRow> rows = abstractionRows(grid, codebook, static_cast<int>(theta), sensorPosition);
  const long long expectedBits = static_cast<long long>(rows.size()) * bits.value + headerBits;
  if (packet.payload.size() != bytesForBits(expectedBits))
    return Rejection{"payload has " + std::to_string(packet.payload.size()) + " bytes, template " +
                     std::to_string(theta) + " at " + toString(sensorPosition) + " needs " +
                     std::to_string(bytesForBits(expectedBits))};
  out.codes.clear();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::uint32_t code = 0;
    reader.read(bits.value, code);  // length checked above
    out.codes.push_back(code);
  }
  if (!reader.atPadding()) return Rejection{"payload has non-zero padding bits"};
  out.theta = static_cast<int>(theta);
  out.interval = static_cast<int>(interval);
  out.rows = std::move(rows);
  out.bits = expectedBits;
  return std::nullopt;
}

}  // namespace mapcomm
