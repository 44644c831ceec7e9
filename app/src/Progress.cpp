#include "mapcomm/app/Progress.hpp"

#include <unistd.h>

namespace mapcomm::app {

Progress::Progress(std::FILE* stream, std::chrono::milliseconds interval)
    : stream_(stream), interval_(interval), enabled_(stream != nullptr && ::isatty(::fileno(stream)) == 1) {}

Progress::~Progress() {
  if (written_) std::fputc('\n', stream_);
}

void Progress::update(int step, int distanceToGoal, long long bits) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (written_ && now - last_ < interval_) return;
  last_ = now;
  written_ = true;
  // \r and erase-to-end-of-line: the line is rewritten in place.
  std::fprintf(stream_, "\rstep %d, distance to goal %d cells, %lld bits\033[K", step, distanceToGoal, bits);
  std::fflush(stream_);
}

}  // namespace mapcomm::app
