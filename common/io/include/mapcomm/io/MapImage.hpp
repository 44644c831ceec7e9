#pragma once
// Map files: grayscale PNG, 16-bit (value = pixel / 65535) or 8-bit (value = pixel / 255).
// Pixel row r, column c is cell [r, c] (row 0 at the top), the project's position convention.
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"

namespace mapcomm::io {

/// Throws std::runtime_error naming the file if it is missing, unreadable or not grayscale.
GridMap loadMapImage(const std::string& path);

/// Writes a 16-bit grayscale PNG atomically (temporary file, then rename).
void saveMapImage(const std::string& path, const GridMap& map);

}  // namespace mapcomm::io
