#pragma once
// A decoder decorator for mapcomm-decoder-timing's child process: forwards every call to the
// real decoder and reports each step's decoder time on a pipe, so that the parent still has the
// times of the completed steps when it kills a run that exceeds its time limit.
#include <memory>
#include <vector>

#include "mapcomm/core/MapDecoder.hpp"

namespace mapcomm::decoder_timing {

class StepTimingDecoder : public MapDecoder {
 public:
  /// After each update() (one per step) writes "step <ms>\n" to `fd`: the time spent in `inner`
  /// since the previous update().
  StepTimingDecoder(std::unique_ptr<MapDecoder> inner, int fd) : inner_(std::move(inner)), fd_(fd) {}
  void addDirect(int cell, double value, double variance, int count) override;
  void addAverage(const std::vector<int>& cells, double value, double variance) override;
  const std::vector<int>& update() override;
  double projectedMeanAt(int cell) const override { return inner_->projectedMeanAt(cell); }
  int cellCount() const override { return inner_->cellCount(); }

 private:
  std::unique_ptr<MapDecoder> inner_;
  int fd_;
  double pendingMs_ = 0.0;
};

}  // namespace mapcomm::decoder_timing
