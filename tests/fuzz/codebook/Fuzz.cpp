// Fuzzes the codebook parser (common/core Codebook::parse) with the file text as input.
// Checks: every failure is std::runtime_error naming the source; an accepted codebook has an odd
// positive window, at least one template, and each template is a partition of part of the window:
// non-empty groups of in-window offsets, no offset in two groups, ordered by first appearance.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "../FuzzSupport.hpp"
#include "mapcomm/core/Codebook.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz-codebook.txt";
  mapcomm::Codebook book;
  try {
    book = mapcomm::Codebook::parse(text, source);
  } catch (const std::runtime_error& e) {
    FUZZ_CHECK(std::string(e.what()).rfind(source + ":", 0) == 0);
    return 0;
  }
  const mapcomm::WindowShape& window = book.window();
  FUZZ_CHECK(window.rows > 0 && window.cols > 0 && window.rows % 2 == 1 && window.cols % 2 == 1);
  FUZZ_CHECK(book.size() >= 1);
  const long long cells = static_cast<long long>(window.rows) * window.cols;
  for (const mapcomm::CompressionTemplate& t : book.templates()) {
    FUZZ_CHECK(!t.name.empty());
    FUZZ_CHECK(t.compressedCellCount() >= 1);
    std::vector<bool> seen(static_cast<std::size_t>(cells), false);
    int previousFirst = -1;
    for (const std::vector<int>& group : t.groups) {
      FUZZ_CHECK(!group.empty());
      FUZZ_CHECK(group.front() > previousFirst);  // groups in order of first appearance
      previousFirst = group.front();
      for (std::size_t i = 0; i < group.size(); ++i) {
        FUZZ_CHECK(group[i] >= 0 && group[i] < cells);
        if (i > 0) FUZZ_CHECK(group[i] > group[i - 1]);
        FUZZ_CHECK(!seen[static_cast<std::size_t>(group[i])]);
        seen[static_cast<std::size_t>(group[i])] = true;
      }
    }
  }
  const int full = book.fullResolutionIndex();
  FUZZ_CHECK(full >= -1 && full < book.size());
  if (full >= 0) FUZZ_CHECK(book.at(full).compressedCellCount() == cells);
  mapcomm::fuzz::markAccepted();
  return 0;
}
