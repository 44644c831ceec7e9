#pragma once
// The memory this process may use, from the operating system, and the check that a map fits
// in it before anything is allocated for the map.
#include <cstdint>
#include <string>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::io {

struct MemoryLimit {
  std::uint64_t bytes = 0;
  std::string source;  // what sets it: "RLIMIT_AS", "RLIMIT_DATA", "cgroup memory.max", "physical memory"
};

/// The smallest of: the address-space and data rlimits, the cgroup's memory limit (v2
/// memory.max or v1 memory.limit_in_bytes) and the physical memory.
MemoryLimit processMemoryLimit();

/// Throws std::runtime_error naming `file` if a run on `grid` needs more than `limit`
/// (estimatedRunBytes), giving the estimated need and the limit.
void checkMapFitsInMemory(const GridShape& grid, const MemoryLimit& limit, const std::string& file);

}  // namespace mapcomm::io
