#include "mapcomm/io/MapImage.hpp"

#include "mapcomm/io/Files.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>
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
    warn(path + ": an 8-bit map image: its values have 256 levels (steps of 1/255), a 16-bit map's 65536; "
                "precision is lost (mapcomm-prepare-map writes 16-bit maps)");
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
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error(path + ": cannot encode the map image");
  writeFileAtomically(path, std::string(png.begin(), png.end()));
}

std::string provenanceYaml(const std::string& mapFile, const MapProvenance& p) {
  const std::string name = std::filesystem::path(mapFile).filename().string();
  YAML::Emitter out;
  out.SetStringFormat(YAML::DoubleQuoted);
  out.SetDoublePrecision(10);
  out << YAML::Comment("Provenance of " + name + ", written by " + p.tool + ".") << YAML::Newline << YAML::BeginMap;
  out << YAML::Key << "map" << YAML::Value << name;
  out << YAML::Key << "map_encoding" << YAML::Value
      << "16-bit grayscale PNG, value = pixel / 65535, pixel row r col c = cell [r, c], row 0 at the top";
  out << YAML::Key << "source" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "file" << YAML::Value << p.source.file;
  out << YAML::Key << "sha256" << YAML::Value;
  if (p.source.sha256) out << *p.source.sha256;
  else out << YAML::Null;
  out << YAML::Key << "driver" << YAML::Value << p.source.driver;
  out << YAML::Key << "band" << YAML::Value << p.source.band;
  out << YAML::Key << "data_type" << YAML::Value << p.source.dataType;
  out << YAML::Key << "elevation_unit" << YAML::Value << p.source.elevationUnit;
  out << YAML::Key << "width" << YAML::Value << p.source.width;
  out << YAML::Key << "height" << YAML::Value << p.source.height << YAML::EndMap;
  out << YAML::Key << "window" << YAML::Value << YAML::Comment("DEM pixels; col, row = top-left, 0-based, row 0 at the top")
      << YAML::BeginMap;
  out << YAML::Key << "col" << YAML::Value << p.windowCol << YAML::Key << "row" << YAML::Value << p.windowRow;
  out << YAML::Key << "width" << YAML::Value << p.windowWidth << YAML::Key << "height" << YAML::Value << p.windowHeight
      << YAML::EndMap;
  out << YAML::Key << "size" << YAML::Value << YAML::Comment("map cells") << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << p.cols << YAML::Key << "height" << YAML::Value << p.rows << YAML::EndMap;
  out << YAML::Key << "resampling" << YAML::Value << p.resampling;
  out << YAML::Key << "formula" << YAML::Value << p.formula;
  out << YAML::Key << "border" << YAML::Value << p.border;
  out << YAML::Key << "min_z" << YAML::Value << p.minZ << YAML::Comment("in the DEM's elevation unit");
  out << YAML::Key << "max_z" << YAML::Value << p.maxZ;
  out << YAML::Key << "created_utc" << YAML::Value << p.createdUtc;
  out << YAML::Key << "tool" << YAML::Value << p.tool;
  out << YAML::Key << "tool_version" << YAML::Value << p.toolVersion << YAML::EndMap;
  if (!out.good()) throw std::runtime_error(mapFile + ".provenance.yaml: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void saveMapWithProvenance(const std::string& path, const GridMap& map, const MapProvenance& provenance) {
  const std::string sidecar = path + ".provenance.yaml";
  writeFileAtomically(sidecar, provenanceYaml(path, provenance));
  try {
    saveMapImage(path, map);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(sidecar, ignored);
    throw;
  }
}

}  // namespace mapcomm::io
