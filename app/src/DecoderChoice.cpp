#include "mapcomm/app/DecoderChoice.hpp"

#include <stdexcept>

#include "mapcomm/core/MapEstimator.hpp"

#ifdef MAPCOMM_HAVE_QP
#include "mapcomm/qp/QpDecoder.hpp"
#endif

namespace mapcomm::app {

DecoderFactory decoderFactoryFor(const Scenario& scenario) {
  if (scenario.decoder != DecoderKind::Qp) return kalmanDecoderFactory(kalmanFactorisation(scenario.decoder));
#ifdef MAPCOMM_HAVE_QP
  return qpDecoderFactory();
#else
  throw std::invalid_argument(scenario.sourceFile + ": decoder 'qp' needs a build with Ipopt (coinor-libipopt-dev)");
#endif
}

}  // namespace mapcomm::app
