#pragma once
// Independent, reproducible random streams, one per purpose and robot, all derived from the
// run's seed: two robots never draw the same noise, and a robot's stream does not depend on how
// many others there are.
#include <cstdint>
#include <random>

namespace mapcomm {

/// What a stream is for. The values are part of the results: never renumber them.
enum class StreamPurpose : std::uint32_t { ActorNoise = 1, TargetWalk = 2, ChannelNoise = 3 };

/// The seed of the stream for `purpose` of the robot `robot` (its index among the robots of its
/// kind, 0-based) towards the peer `peer` (a Sensor's channel noise is drawn per Actor, so that
/// the order in which two Actors' plans arrive changes nothing). Robot 0's stream towards peer 0
/// is that of the one-robot runs before teams existed.
inline std::uint64_t streamSeed(std::uint64_t seed, StreamPurpose purpose, std::uint32_t robot = 0, std::uint32_t peer = 0) {
  const std::uint32_t low = static_cast<std::uint32_t>(seed), high = static_cast<std::uint32_t>(seed >> 32);
  std::uint32_t words[2];
  if (robot == 0 && peer == 0) {
    std::seed_seq sequence{low, high, static_cast<std::uint32_t>(purpose)};
    sequence.generate(words, words + 2);
  } else {
    std::seed_seq sequence{low, high, static_cast<std::uint32_t>(purpose), robot, peer};
    sequence.generate(words, words + 2);
  }
  return (static_cast<std::uint64_t>(words[0]) << 32) | words[1];
}

}  // namespace mapcomm
