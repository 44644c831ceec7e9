#include "DemReader.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <vector>

#include <cpl_error.h>
#include <gdal.h>

namespace mapcomm::prepare_map {

namespace {

void registerDriversOnce() {
  static std::once_flag flag;
  std::call_once(flag, [] { GDALAllRegister(); });
}

// Silences GDAL's own printing for the lifetime of the guard; the caller reports
// CPLGetLastErrorMsg() in its own message instead.
struct QuietGdal {
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  static std::string lastMessage() {
    const char* message = CPLGetLastErrorMsg();
    return message != nullptr && *message != '\0' ? std::string(message) : std::string();
  }
};

}  // namespace

struct DemReader::Impl {
  GDALDatasetH dataset = nullptr;
  GDALRasterBandH band = nullptr;
};

DemReader::DemReader(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  registerDriversOnce();
  QuietGdal quiet;
  impl_->dataset =
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr, nullptr, nullptr);
  if (impl_->dataset == nullptr) {
    // GDAL also opens names that are not files (e.g. NETCDF:"file.nc":var, /vsizip/...), so
    // "does not exist" is said only for a plain path.
    std::error_code ec;
    if (path.find(':') == std::string::npos && path.rfind("/vsi", 0) != 0 && !std::filesystem::exists(path, ec))
      throw DemError("DEM '" + path + "': no such file");
    const std::string reason = QuietGdal::lastMessage();
    throw DemError("DEM '" + path + "': GDAL cannot read it as a raster" + (reason.empty() ? "" : " (" + reason + ")"));
  }
  if (GDALGetRasterCount(impl_->dataset) < 1) {
    GDALClose(impl_->dataset);
    impl_->dataset = nullptr;
    throw DemError("DEM '" + path + "': the file has no raster band");
  }
  impl_->band = GDALGetRasterBand(impl_->dataset, 1);
  width_ = GDALGetRasterXSize(impl_->dataset);
  height_ = GDALGetRasterYSize(impl_->dataset);
  if (impl_->band == nullptr || width_ <= 0 || height_ <= 0) {
    GDALClose(impl_->dataset);
    impl_->dataset = nullptr;
    throw DemError("DEM '" + path + "': band 1 is empty or unreadable");
  }
}

DemReader::~DemReader() {
  if (impl_ && impl_->dataset != nullptr) GDALClose(impl_->dataset);
}

std::string DemReader::driverName() const {
  GDALDriverH driver = GDALGetDatasetDriver(impl_->dataset);
  return driver != nullptr ? GDALGetDriverShortName(driver) : "";
}

std::string DemReader::dataTypeName() const { return GDALGetDataTypeName(GDALGetRasterDataType(impl_->band)); }

std::string DemReader::unitType() const {
  const char* unit = GDALGetRasterUnitType(impl_->band);
  return unit != nullptr ? unit : "";
}

bool DemReader::hasNoDataValue() const {
  int has = 0;
  GDALGetRasterNoDataValue(impl_->band, &has);
  return has != 0;
}

double DemReader::noDataValue() const {
  int has = 0;
  return GDALGetRasterNoDataValue(impl_->band, &has);
}

DemPatch DemReader::read(const PixelWindow& region) const {
  if (region.col < 0 || region.row < 0 || region.width <= 0 || region.height <= 0 ||
      region.col + region.width > width_ || region.row + region.height > height_)
    throw DemError("DEM '" + path_ + "': read region outside the raster");
  const std::size_t count = static_cast<std::size_t>(region.width) * static_cast<std::size_t>(region.height);
  DemPatch patch;
  patch.demWidth = width_;
  patch.demHeight = height_;
  patch.region = region;
  patch.elevation.assign(count, 0.0);
  patch.valid.assign(count, true);

  QuietGdal quiet;
  if (GDALRasterIO(impl_->band, GF_Read, region.col, region.row, region.width, region.height, patch.elevation.data(),
                   region.width, region.height, GDT_Float64, 0, 0) != CE_None)
    throw DemError("DEM '" + path_ + "': reading band 1 failed (" + QuietGdal::lastMessage() + ")");

  int hasNoData = 0;
  const double noData = GDALGetRasterNoDataValue(impl_->band, &hasNoData);
  for (std::size_t i = 0; i < count; ++i) {
    const double v = patch.elevation[i];
    if (!std::isfinite(v) || (hasNoData && (v == noData || (std::isnan(noData) && std::isnan(v)))))
      patch.valid[i] = false;
  }

  // An explicit mask (alpha band, per-dataset mask) may hide further pixels.
  const int flags = GDALGetMaskFlags(impl_->band);
  if ((flags & GMF_ALL_VALID) == 0 && (flags & GMF_NODATA) == 0) {
    GDALRasterBandH mask = GDALGetMaskBand(impl_->band);
    std::vector<std::uint8_t> bytes(count, 255);
    if (mask == nullptr || GDALRasterIO(mask, GF_Read, region.col, region.row, region.width, region.height,
                                        bytes.data(), region.width, region.height, GDT_Byte, 0, 0) != CE_None)
      throw DemError("DEM '" + path_ + "': reading the mask of band 1 failed (" + QuietGdal::lastMessage() + ")");
    for (std::size_t i = 0; i < count; ++i)
      if (bytes[i] == 0) patch.valid[i] = false;
  }
  return patch;
}

}  // namespace mapcomm::prepare_map
