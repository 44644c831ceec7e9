#include "StepTimingDecoder.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace mapcomm::decoder_timing {
namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

void StepTimingDecoder::addDirect(int cell, double value, double variance, int count) {
  const auto t = Clock::now();
  inner_->addDirect(cell, value, variance, count);
  pendingMs_ += msSince(t);
}

void StepTimingDecoder::addAverage(const std::vector<int>& cells, double value, double variance) {
  const auto t = Clock::now();
  inner_->addAverage(cells, value, variance);
  pendingMs_ += msSince(t);
}

const std::vector<int>& StepTimingDecoder::update() {
  const auto t = Clock::now();
  const std::vector<int>& changed = inner_->update();
  pendingMs_ += msSince(t);
  char line[64];
  const int n = std::snprintf(line, sizeof line, "step %.6f\n", pendingMs_);
  if (n > 0 && ::write(fd_, line, static_cast<std::size_t>(n)) < 0) {
  }  // the parent may be gone; nothing to do
  pendingMs_ = 0.0;
  return changed;
}

}  // namespace mapcomm::decoder_timing
