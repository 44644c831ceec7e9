#pragma once
// Transport-independent messages between the robots. The DDS adapter (transport/) converts
// them one-to-one to and from the IDL types; the in-process loop passes them directly, so both
// runs go through the same bit packing and validation.
#include <cstdint>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// Sensor -> Actor at step t: the abstraction theta_t of the Sensor's window, bit-packed.
/// payload = theta in n_a bits (omitted in FI), then the k quantised values in n_m bits each,
/// most significant bit first, zero-padded to whole bytes: ceil(n / 8) bytes.
struct AbstractionPacket {
  std::uint32_t step = 0;
  Cell sensorPosition;
  std::vector<std::uint8_t> payload;
};

/// Actor -> Sensor at step t: the Actor's position p^A_t and its previous plan pi*_{t-1}.
struct PlanPacket {
  std::uint32_t step = 0;
  Cell actorPosition;
  std::vector<Cell> path;                    // pi*_{t-1}, from p^A_t to the goal
  std::vector<std::uint32_t> appliedSteps;   // abstraction steps applied since the last plan
  bool finished = false;                     // the Actor has stopped (goal reached or step limit)
};

}  // namespace mapcomm
