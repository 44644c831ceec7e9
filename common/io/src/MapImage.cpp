#include "mapcomm/io/MapImage.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "mapcomm/io/Files.hpp"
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
  if (!std::filesystem::exists(path)) throw FileNotFound(path + ": map file does not exist");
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
  out.SetDoublePrecision(10);
  auto text = [&](const char* key, const std::string& value) {
    out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
  };
  auto number = [&](const char* key, auto value) { out << YAML::Key << key << YAML::Value << value; };
  auto section = [&](const char* key, const char* comment) {
    out << YAML::Key << key << YAML::Value;
    if (comment) out << YAML::Comment(comment);
    out << YAML::BeginMap;
  };
  out << YAML::Comment("Provenance of " + name + ", written by " + p.tool + ".") << YAML::BeginMap;
  text("map", name);
  text("map_encoding", "16-bit grayscale PNG, value = pixel / 65535, pixel row r col c = cell [r, c], row 0 at the top");
  section("source", nullptr);
  text("file", p.source.file);
  if (p.source.sha256) text("sha256", *p.source.sha256);
  else out << YAML::Key << "sha256" << YAML::Value << YAML::Null;
  text("driver", p.source.driver);
  number("band", p.source.band);
  text("data_type", p.source.dataType);
  text("elevation_unit", p.source.elevationUnit);
  number("width", p.source.width);
  number("height", p.source.height);
  out << YAML::EndMap;
  section("window", "DEM pixels; col, row = top-left, 0-based, row 0 at the top");
  number("col", p.windowCol);
  number("row", p.windowRow);
  number("width", p.windowWidth);
  number("height", p.windowHeight);
  out << YAML::EndMap;
  section("size", "map cells");
  number("width", p.cols);
  number("height", p.rows);
  out << YAML::EndMap;
  text("resampling", p.resampling);
  text("formula", p.formula);
  text("border", p.border);
  number("min_z", p.minZ);
  out << YAML::Comment("in the DEM's elevation unit");
  number("max_z", p.maxZ);
  text("created_utc", p.createdUtc);
  text("tool", p.tool);
  text("tool_version", p.toolVersion);
  out << YAML::EndMap;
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
