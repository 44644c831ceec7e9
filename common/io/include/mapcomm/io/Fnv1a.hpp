#pragma once
// FNV-1a, 64 bits: the scenario hash both robots compare in the handshake (ScenarioLoader).
// One multiply per byte: a 4096 x 4096 map of doubles (128 MiB) takes a few tenths of a second
// here (bench/CoreBench.cpp, Map4096AS, counter map_hash_ms).
#include <cstddef>
#include <cstdint>
#include <string>

namespace mapcomm::io {

struct Fnv1a {
  std::uint64_t value = 1469598103934665603ULL;
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      value ^= bytes[i];
      value *= 1099511628211ULL;
    }
  }
  void add(const std::string& s) { add(s.data(), s.size()); }
};

}  // namespace mapcomm::io
