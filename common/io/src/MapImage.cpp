#include "mapcomm/io/MapImage.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace mapcomm::io {

GridMap loadMapImage(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": map file does not exist");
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
