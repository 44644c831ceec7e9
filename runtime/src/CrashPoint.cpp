#include "mapcomm/runtime/CrashPoint.hpp"

#include <csignal>
#include <cstdlib>

namespace mapcomm::runtime {

void crashPoint(const char* kind, std::int64_t step) {
  static const char* const crash = std::getenv("MAPCOMM_TEST_CRASH");
  static const char* const stall = std::getenv("MAPCOMM_TEST_STALL");
  if (crash == nullptr && stall == nullptr) return;
  const std::string point = step < 0 ? std::string(kind) : std::string(kind) + ":" + std::to_string(step);
  if (crash && point == crash) std::raise(SIGKILL);
  if (stall && point == stall) std::raise(SIGSTOP);  // the test sends SIGCONT
}

}  // namespace mapcomm::runtime
