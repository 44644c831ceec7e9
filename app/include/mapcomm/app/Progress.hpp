#pragma once
// One status line for long runs, rewritten in place on a terminal: the step, the Actor's
// distance to the goal and the bits received so far. Silent when the stream is not a terminal
// (isatty), so that logs and pipes stay clean. Used by mapcomm-simulate and by mapcomm-actor (on
// mapcomm-run's terminal, passed down as --progress-fd).
#include <chrono>
#include <cstdio>

namespace mapcomm::app {

class Progress {
 public:
  /// Writes to `stream` (stderr by default) if it is a terminal, at most every `interval`.
  explicit Progress(std::FILE* stream = stderr, std::chrono::milliseconds interval = std::chrono::milliseconds(200));
  ~Progress();  // rewrites the line with the last update() and ends it, if anything was written
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }
  /// Reports after step `step` (0-based): `distanceToGoal` in cells (Manhattan), `bits` so far.
  void update(int step, int distanceToGoal, long long bits);

 private:
  std::FILE* stream_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_{};
  bool enabled_ = false;
  bool written_ = false;
  int step_ = 0, distance_ = 0;  // the last update()'s, shown at the end
  long long bits_ = 0;
  void write();
};

}  // namespace mapcomm::app
