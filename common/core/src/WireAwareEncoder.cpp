#include "mapcomm/core/WireAwareEncoder.hpp"

#include <algorithm>
#include <limits>

#include "mapcomm/core/BitPacking.hpp"

namespace mapcomm {

WireAwareChoice selectWireAware(const EncoderChoice& as, const EncoderParams& encoder, const BitParams& bits,
                                int maxInterval) {
  const std::size_t templates = as.costs.size();
  std::vector<double> residual(templates);
  double bestResidual = std::numeric_limits<double>::infinity();
  for (std::size_t theta = 0; theta < templates; ++theta) {
    residual[theta] = as.costs[theta] - encoder.lambdaPerCell * as.sentCells[theta];
    bestResidual = std::min(bestResidual, residual[theta]);
  }
  const double delta = std::max(0.0, as.unsentCost - bestResidual);
  const double lambdaPerBit = encoder.lambdaPerCell / bits.value;
  WireAwareChoice best;
  best.cost = std::numeric_limits<double>::infinity();
  for (std::size_t theta = 0; theta < templates; ++theta) {
    const double payloadBits = bits.index + static_cast<double>(as.sentCells[theta]) * bits.value;
    for (int k = 1; k <= maxInterval; ++k) {
      const double cost = residual[theta] + lambdaPerBit * (payloadBits + gammaBits(static_cast<std::uint32_t>(k))) +
                          delta * (k - 1) / 2.0 + lambdaPerBit * encoder.messageBits / k;
      if (cost < best.cost) best = WireAwareChoice{static_cast<int>(theta), k, cost};
    }
  }
  return best;
}

}  // namespace mapcomm
