#pragma once
// The codebook of compression templates agreed by both robots (the paper's Theta).
//
// File format (human-readable, one file per codebook):
//   # comment lines and blank lines are ignored
//   window <rows> <cols>
//   template <name>
//   <rows lines of <cols> characters>      one label character per window cell
//   template <name>
//   ...
// Cells that share a label character form one compressed cell (their mean is sent).
// '.' means no information for that cell; '#' makes each such cell a compressed cell of its own
// (full resolution). Template indices are 0-based in the order of the file.
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// One compression template: a partition of (part of) the window into groups of window cells.
struct CompressionTemplate {
  std::string name;
  /// groups[i] holds the window offsets (row * window.cols + col) of compressed cell i,
  /// ordered by the first appearance of the group in a row-major scan of the window.
  std::vector<std::vector<int>> groups;
  int compressedCellCount() const { return static_cast<int>(groups.size()); }  // k (nominal)
};

class Codebook {
 public:
  /// Parses and validates a codebook file. Throws std::runtime_error naming the file and line.
  static Codebook load(const std::string& path);
  /// Parses text (same format); `source` names it in error messages.
  static Codebook parse(const std::string& text, const std::string& source);

  const WindowShape& window() const { return window_; }
  const std::vector<CompressionTemplate>& templates() const { return templates_; }
  const CompressionTemplate& at(int theta) const { return templates_.at(static_cast<std::size_t>(theta)); }
  int size() const { return static_cast<int>(templates_.size()); }
  /// Index of the template that sends every window cell on its own, or -1 if there is none.
  int fullResolutionIndex() const;

  /// Throws std::invalid_argument if the codebook has more than 2^indexBits templates.
  void checkIndexBits(int indexBits, const std::string& source) const;

 private:
  WindowShape window_;
  std::vector<CompressionTemplate> templates_;
};

/// Bits of one abstraction message (the paper's equation 1): n = k * n_m + n_a.
inline long long messageBits(int k, int valueBits, int indexBits) {
  return static_cast<long long>(k) * valueBits + indexBits;
}

}  // namespace mapcomm
