// Fuzzes the map image loader (common/io MapImage: loadMapImage) with the file's bytes as input,
// written to map.png in a scratch folder (OpenCV picks the decoder by content, so other image
// formats are reached too).
// Checks: every failure is std::runtime_error naming the file; an accepted map has rows x cols
// values, all in [0, 1].
// OpenCV's decoders allocate what the header declares (up to 2^30 pixels by default); the harness
// lowers that limit to 2^22 pixels (CV_IO_MAX_IMAGE_PIXELS; a 2048 x 2048 map) so that a header
// claiming a huge image is refused instead of hitting libFuzzer's memory limit.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "../FuzzSupport.hpp"
#include "mapcomm/io/MapImage.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("CV_IO_MAX_IMAGE_PIXELS", "4194304", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = (mapcomm::fuzz::scratchFolder() / "map.png").string();
  mapcomm::fuzz::writeBytes(path, data, size);
  mapcomm::GridMap map;
  try {
    map = mapcomm::io::loadMapImage(path);
  } catch (const std::runtime_error& e) {
    FUZZ_CHECK(std::string(e.what()).find(path) != std::string::npos);
    return 0;
  }
  const mapcomm::GridShape& grid = map.shape();
  FUZZ_CHECK(grid.rows > 0 && grid.cols > 0);
  FUZZ_CHECK(map.values().size() == static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.cols));
  for (const double v : map.values()) FUZZ_CHECK(v >= 0.0 && v <= 1.0);
  mapcomm::fuzz::markAccepted();
  return 0;
}
