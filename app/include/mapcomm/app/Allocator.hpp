#pragma once
// The programs' allocator setting: io::keepFreedMemory (mapcomm/io/Allocator.hpp), which the
// Python module shares.
#include "mapcomm/io/Allocator.hpp"

namespace mapcomm::app {

using io::keepFreedMemory;

}  // namespace mapcomm::app
