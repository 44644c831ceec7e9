#pragma once
// The Actor's decoder named by the scenario's `decoder` key.
#include "mapcomm/core/MapDecoder.hpp"
#include "mapcomm/core/Scenario.hpp"

namespace mapcomm::app {

/// "kalman": the exact Kalman decoder; "qp": the predecessor's QP baseline (common/qp), if this
/// build has Ipopt, else std::invalid_argument naming the scenario file.
DecoderFactory decoderFactoryFor(const Scenario& scenario);

}  // namespace mapcomm::app
