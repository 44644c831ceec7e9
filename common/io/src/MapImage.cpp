#include "mapcomm/io/MapImage.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "mapcomm/io/MemoryLimit.hpp"

namespace mapcomm::io {

std::optional<GridShape> pngSize(const std::string& path) {
  // Signature (8 bytes), then the IHDR chunk: length (4), "IHDR" (4), width (4), height (4), big-endian.
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24];
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return std::nullopt;
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(signature, signature + 8, header) || !std::equal(header + 12, header + 16, "IHDR")) return std::nullopt;
  auto word = [&](int at) {
    return (std::uint32_t{header[at]} << 24) | (std::uint32_t{header[at + 1]} << 16) | (std::uint32_t{header[at + 2]} << 8) |
           std::uint32_t{header[at + 3]};
  };
  const std::uint32_t width = word(16), height = word(20);
  if (width == 0 || height == 0 || width > 0x7fffffff || height > 0x7fffffff) return std::nullopt;
  return GridShape{static_cast<int>(height), static_cast<int>(width)};
}

GridMap loadMapImage(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": map file does not exist");
  if (const std::optional<GridShape> size = pngSize(path)) checkMapFitsInMemory(*size, processMemoryLimit(), path);
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error(path + ": not a readable image (expected a grayscale PNG)");
  if (image.channels() != 1)
    throw std::runtime_error(path + ": map image has " + std::to_string(image.channels()) +
                             " channels, expected 1 (grayscale)");
  double scale = 0.0;
  if (image.depth() == CV_16U) {
    scale = 1.0 / 65535.0;
  } else if (image.depth() == CV_8U) {
    scale = 1.0 / 255.0;
  } else {
    throw std::runtime_error(path + ": map image must be 8- or 16-bit grayscale");
  }
  std::vector<double> values(static_cast<std::size_t>(image.rows) * static_cast<std::size_t>(image.cols));
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const double pixel = image.depth() == CV_16U ? image.at<std::uint16_t>(r, c) : image.at<std::uint8_t>(r, c);
      values[static_cast<std::size_t>(r) * image.cols + c] = pixel * scale;
    }
  }
  return GridMap(GridShape{image.rows, image.cols}, std::move(values));
}

void saveMapImage(const std::string& path, const GridMap& map) {
  cv::Mat image(map.shape().rows, map.shape().cols, CV_16UC1);
  for (int r = 0; r < map.shape().rows; ++r)
    for (int c = 0; c < map.shape().cols; ++c)
      image.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(std::lround(map.at(Cell{r, c}) * 65535.0));
  const std::string temporary = path + ".tmp.png";
  if (!cv::imwrite(temporary, image)) throw std::runtime_error(path + ": cannot write map image");
  std::filesystem::rename(temporary, path);
}

}  // namespace mapcomm::io
