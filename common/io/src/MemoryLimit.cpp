#include "mapcomm/io/MemoryLimit.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mapcomm/core/RunMemory.hpp"

namespace mapcomm::io {
namespace {

void lower(MemoryLimit& limit, std::uint64_t bytes, const char* source) {
  if (bytes > 0 && bytes < limit.bytes) limit = MemoryLimit{bytes, source};
}

void lowerByRlimit(MemoryLimit& limit, int resource, const char* source) {
  rlimit value{};
  if (::getrlimit(resource, &value) == 0 && value.rlim_cur != RLIM_INFINITY)
    lower(limit, static_cast<std::uint64_t>(value.rlim_cur), source);
}

// A cgroup limit file holds a byte count, or "max" (v2) / a huge number (v1) for none.
void lowerByFile(MemoryLimit& limit, const char* path, const char* source) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return;
  try {
    lower(limit, std::stoull(text), source);
  } catch (const std::exception&) {
  }
}

std::string gigabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GB", static_cast<double>(bytes) / 1e9);
  return text;
}

}  // namespace

MemoryLimit processMemoryLimit() {
  MemoryLimit limit{UINT64_MAX, "none"};
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0) lower(limit, static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize), "physical memory");
  lowerByRlimit(limit, RLIMIT_AS, "RLIMIT_AS");
  lowerByRlimit(limit, RLIMIT_DATA, "RLIMIT_DATA");
  lowerByFile(limit, "/sys/fs/cgroup/memory.max", "cgroup memory.max");
  lowerByFile(limit, "/sys/fs/cgroup/memory/memory.limit_in_bytes", "cgroup memory.limit_in_bytes");
  return limit;
}

void checkMapFitsInMemory(const GridShape& grid, const MemoryLimit& limit, const std::string& file) {
  const std::uint64_t cells = static_cast<std::uint64_t>(grid.rows) * static_cast<std::uint64_t>(grid.cols);
  const std::uint64_t need = estimatedRunBytes(grid);
  std::ostringstream message;
  if (cells > static_cast<std::uint64_t>(INT32_MAX)) {
    message << file << ": a " << grid.rows << " x " << grid.cols << " map has more than 2^31 - 1 cells (cell indices are 32-bit)";
    throw std::runtime_error(message.str());
  }
  if (need <= limit.bytes) return;
  message << file << ": a " << grid.rows << " x " << grid.cols << " map needs about " << gigabytes(need) << " ("
          << runBytesPerCell() << " bytes per cell), more than the " << gigabytes(limit.bytes) << " this process may use ("
          << limit.source << "); use a smaller or cropped map";
  throw std::runtime_error(message.str());
}

}  // namespace mapcomm::io
