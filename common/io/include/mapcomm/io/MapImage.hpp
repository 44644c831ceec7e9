#pragma once
// Map files: grayscale PNG, 16-bit (value = pixel / 65535) or 8-bit (value = pixel / 255).
// Pixel row r, column c is cell [r, c] (row 0 at the top), the project's position convention.
#include <optional>
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::io {

/// Throws std::runtime_error naming the file if it is missing, unreadable or not grayscale.
/// Before decoding, checks that a run on a map of the image's size fits in the memory the
/// process may use (MemoryLimit.hpp; PNG files only, whose size is in their header).
GridMap loadMapImage(const std::string& path);

/// The size a PNG file's header gives, without decoding it; nothing if not a PNG.
std::optional<GridShape> pngSize(const std::string& path);

/// Writes a 16-bit grayscale PNG atomically (temporary file, then rename).
void saveMapImage(const std::string& path, const GridMap& map);

}  // namespace mapcomm::io
