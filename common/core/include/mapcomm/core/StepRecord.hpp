#pragma once
// One step of a run as the Actor saw it: a row of steps.csv. Written by the agents, read by the
// outputs (io), the pictures and the summaries, which need nothing else of the agents.
#include <cstddef>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// One step as the Actor saw it (a row of steps.csv).
struct StepRecord {
  int step = 0;
  Cell actorPosition;           // p^A_t, where the Actor measured
  Cell goal;                    // p^A_G(t)
  bool informed = false;        // an abstraction was applied this step
  Cell sensorPosition{-1, -1};  // p^S_t of the applied abstraction
  int theta = -1;               // applied template (-1: none)
  int k = 0;                    // compressed cells applied
  int interval = 0;             // steps from this exchange to the next (0: no exchange this step)
  long long bits = 0;           // n_t
  std::size_t packedBytes = 0;  // packed_bytes: the bit-packed abstraction, ceil(n_t / 8), no framing
  std::size_t cdrBytes = 0;     // cdr_bytes: its serialized sample (CDR, encapsulation included)
  double decoderMs = 0.0;       // Actor: own measurement + abstraction fusion + solve
  double encoderMs = 0.0;       // Sensor: selection (filled by the Sensor's side)
  double plannerMs = 0.0;
  double enteredCost = 0.0;     // x_p + a (true x) of the cell entered at the end of the step
};

}  // namespace mapcomm
