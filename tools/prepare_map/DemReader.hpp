#pragma once
// Reading elevation models with GDAL: band 1 of any raster GDAL opens (GeoTIFF, 16-bit PNG,
// netCDF, the PDS formats of HiRISE DTMs, ...), as doubles in the raster's own unit.
//
// Nodata: a pixel is nodata if it equals the band's nodata value, is NaN or infinite, or is
// masked out by the band's mask (an alpha band or a per-dataset mask). The reader reports it in
// DemPatch::valid; the caller decides (mapcomm-prepare-map refuses nodata inside the window and
// drops nodata neighbours outside it).
#include <memory>
#include <stdexcept>
#include <string>

#include "Inclination.hpp"

namespace mapcomm::prepare_map {

/// GDAL cannot open the file, or it has no raster band, or a read fails. The message names the file.
class DemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DemReader {
 public:
  /// Opens `path` read-only. Throws DemError naming the file and GDAL's reason.
  explicit DemReader(const std::string& path);
  ~DemReader();
  DemReader(const DemReader&) = delete;
  DemReader& operator=(const DemReader&) = delete;

  const std::string& path() const { return path_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::string driverName() const;    // GDAL's short name, e.g. "GTiff", "PNG"
  std::string dataTypeName() const;  // band 1's type, e.g. "Float32", "UInt16"
  std::string unitType() const;      // band 1's unit ("" if the file does not say)
  bool hasNoDataValue() const;
  double noDataValue() const;  // meaningful only if hasNoDataValue()

  /// Elevations of band 1 over `region` (which must lie inside the raster).
  DemPatch read(const PixelWindow& region) const;

 private:
  struct Impl;
  std::string path_;
  int width_ = 0;
  int height_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mapcomm::prepare_map
