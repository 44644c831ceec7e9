#include "mapcomm/app/CrashPoint.hpp"

#include <csignal>
#include <cstdlib>

namespace mapcomm::app {

void crashPoint(const char* kind, std::int64_t step) {
  static const char* const wanted = std::getenv("MAPCOMM_TEST_CRASH");
  if (wanted == nullptr) return;
  const std::string point = step < 0 ? std::string(kind) : std::string(kind) + ":" + std::to_string(step);
  if (point == wanted) std::raise(SIGKILL);
}

}  // namespace mapcomm::app
