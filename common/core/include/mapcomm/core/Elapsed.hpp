#pragma once
// Wall time of the core's steps, for the timing columns of the outputs (never for decisions).
#include <chrono>

namespace mapcomm {

using SteadyClock = std::chrono::steady_clock;

/// Milliseconds from `start` to now.
inline double millisecondsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

}  // namespace mapcomm
