#pragma once
// Map files: grayscale PNG, 16-bit (value = pixel / 65535) or 8-bit (value = pixel / 255, read with
// a warning: io::warn).
// Pixel row r, column c is cell [r, c] (row 0 at the top), the project's position convention.
#include <optional>
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::io {

/// Throws std::runtime_error naming the file if it is missing, unreadable or not grayscale.
/// An 8-bit map is accepted with a warning (io::warn) naming the file and the lost precision.
/// Before decoding, checks that a run on a map of the image's size fits in the memory the
/// process may use (MemoryLimit.hpp; PNG files only, whose size is in their header).
GridMap loadMapImage(const std::string& path);

/// The size a PNG file's header gives, without decoding it; nothing if not a PNG.
std::optional<GridShape> pngSize(const std::string& path);

/// Writes a 16-bit grayscale PNG atomically (io::writeFileAtomically).
void saveMapImage(const std::string& path, const GridMap& map);

/// Where a map file came from: MAP.png.provenance.yaml, written by mapcomm-prepare-map.
struct MapProvenance {
  struct Source {
    std::string file;                   // the DEM's file name
    std::optional<std::string> sha256;  // of the DEM file (none if it is not a regular file)
    std::string driver, dataType, elevationUnit;
    int band = 1, width = 0, height = 0;
  } source;
  int windowCol = 0, windowRow = 0, windowWidth = 0, windowHeight = 0;  // DEM pixels, top-left 0-based
  int cols = 0, rows = 0;                                              // map cells
  std::string resampling, formula, border;
  double minZ = 0.0, maxZ = 0.0;  // in the DEM's elevation unit
  std::string createdUtc, tool, toolVersion;
};

/// The provenance file's YAML text for map file `mapFile` (its name is recorded).
std::string provenanceYaml(const std::string& mapFile, const MapProvenance& provenance);

/// Writes `path` (saveMapImage) and `path`.provenance.yaml, each atomically; if the map cannot be
/// written the provenance file is removed again, so that neither or both are new.
void saveMapWithProvenance(const std::string& path, const GridMap& map, const MapProvenance& provenance);

}  // namespace mapcomm::io
