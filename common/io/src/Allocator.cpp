#include "mapcomm/io/Allocator.hpp"

#include <malloc.h>

namespace mapcomm::io {

void keepFreedMemory() {
  // glibc: serve blocks below 64 MB from the heap, and return heap memory to the system only
  // when over 256 MB are free at its top.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace mapcomm::io
