#include "DemReader.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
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

// --- SHA-256 (FIPS 180-4) ----------------------------------------------------------------------

namespace {

class Sha256 {
 public:
  void update(const unsigned char* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      block_[blockSize_++] = data[i];
      if (blockSize_ == 64) {
        compress();
        blockSize_ = 0;
      }
    }
    bytes_ += size;
  }

  std::string hexDigest() {
    const std::uint64_t bits = bytes_ * 8;
    const unsigned char pad = 0x80;
    update(&pad, 1);
    const unsigned char zero = 0;
    while (blockSize_ != 56) update(&zero, 1);
    unsigned char length[8];
    for (int i = 0; i < 8; ++i) length[i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
    update(length, 8);
    static const char* digits = "0123456789abcdef";
    std::string hex;
    for (std::uint32_t word : h_)
      for (int shift = 28; shift >= 0; shift -= 4) hex += digits[(word >> shift) & 0xF];
    return hex;
  }

 private:
  static std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

  void compress() {
    static constexpr std::array<std::uint32_t, 64> k = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
    std::array<std::uint32_t, 64> w{};
    for (int t = 0; t < 16; ++t)
      w[t] = (std::uint32_t{block_[4 * t]} << 24) | (std::uint32_t{block_[4 * t + 1]} << 16) |
             (std::uint32_t{block_[4 * t + 2]} << 8) | std::uint32_t{block_[4 * t + 3]};
    for (int t = 16; t < 64; ++t) {
      const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
      const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
      w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
    for (int t = 0; t < 64; ++t) {
      const std::uint32_t s1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
      const std::uint32_t ch = (e & f) ^ (~e & g);
      const std::uint32_t t1 = h + s1 + ch + k[t] + w[t];
      const std::uint32_t s0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
      const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
      const std::uint32_t t2 = s0 + maj;
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h_[0] += a;
    h_[1] += b;
    h_[2] += c;
    h_[3] += d;
    h_[4] += e;
    h_[5] += f;
    h_[6] += g;
    h_[7] += h;
  }

  std::array<std::uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                      0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<unsigned char, 64> block_{};
  std::size_t blockSize_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace

std::string sha256OfBytes(const std::string& bytes) {
  Sha256 hash;
  hash.update(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  return hash.hexDigest();
}

std::string sha256OfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("'" + path + "': cannot open the file to hash it");
  Sha256 hash;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    if (got > 0) hash.update(reinterpret_cast<const unsigned char*>(buffer.data()), static_cast<std::size_t>(got));
  }
  if (in.bad()) throw std::runtime_error("'" + path + "': read error while hashing");
  return hash.hexDigest();
}

}  // namespace mapcomm::prepare_map
