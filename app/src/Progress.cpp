#include "mapcomm/app/Progress.hpp"

#include <unistd.h>

namespace mapcomm::app {

Progress::Progress(std::FILE* stream, std::chrono::milliseconds interval)
    : stream_(stream), interval_(interval), enabled_(stream != nullptr && ::isatty(::fileno(stream)) == 1) {}

Progress::~Progress() {
  if (!written_) return;
  write();  // the last step, which the interval may have held back
  std::fputc('\n', stream_);
  std::fflush(stream_);
}

void Progress::write() {
  // \r and erase-to-end-of-line: the line is rewritten in place.
  std::fprintf(stream_, "\rstep %d, distance to goal %d cells, %lld bits\033[K", step_, distance_, bits_);
  std::fflush(stream_);
}

void Progress::update(int step, int distanceToGoal, long long bits) {
  if (!enabled_) return;
  step_ = step;
  distance_ = distanceToGoal;
  bits_ = bits;
  const auto now = std::chrono::steady_clock::now();
  if (written_ && now - last_ < interval_) return;
  last_ = now;
  written_ = true;
  write();
}

}  // namespace mapcomm::app
