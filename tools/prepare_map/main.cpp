// mapcomm-prepare-map: turns a DEM (any raster GDAL reads) into a map file of the project, the
// paper's normalised inclination (see Inclination.hpp for the formula, the border rule and the
// resampling), with a provenance file beside it (io::saveMapWithProvenance). Also prints the
// statistics of map files (MapStats.hpp).
//
// Exit codes: 0 success, 2 bad input or usage (nothing written), 6 the machine failed while
// writing (a full disk, an I/O error: nothing left behind either), 1 any other unexpected failure.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "DemReader.hpp"
#include "Inclination.hpp"
#include "MapStats.hpp"
#include "mapcomm/app/CommandLine.hpp"
#include "mapcomm/app/ExitCodes.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/io/MapImage.hpp"
#include "mapcomm/io/Sha256.hpp"

#ifndef MAPCOMM_VERSION
#define MAPCOMM_VERSION "unknown"
#endif

namespace fs = std::filesystem;
using namespace mapcomm::prepare_map;

namespace {

constexpr const char* kTool = "mapcomm-prepare-map";
constexpr const char* kFormula =
    "z_j = sum over the 8 neighbours j' of cell j of |y_j - y_j'| (y = elevation); "
    "x_j = (z_j - min z) / (max z - min z)";
constexpr const char* kBorder =
    "neighbours outside the window are taken from the surrounding DEM where it has them; "
    "neighbours outside the DEM or on nodata are dropped";

const char* kDescription =
    "mapcomm-prepare-map DEM --out MAP.png [--window COL,ROW,WIDTH,HEIGHT] [--size WxH]\n"
    "mapcomm-prepare-map --stats MAP.png [MAP.png ...]\n"
    "\n"
    "Computes the normalised inclination map of a DEM (band 1 of any raster GDAL reads: GeoTIFF,\n"
    "16-bit PNG, netCDF, PDS, ...) and writes it as a 16-bit grayscale PNG (value = pixel / 65535,\n"
    "pixel row r, column c = cell [r, c], row 0 at the top), with MAP.png.provenance.yaml beside it.\n"
    "\n"
    "  z_j = sum over the 8 neighbours j' of |y_j - y_j'|,  x_j = (z_j - min z) / (max z - min z)\n";

const char* kFooter =
    "Edge cells of the window take their neighbours from the DEM around it; only neighbours outside\n"
    "the DEM drop. --size resamples by area averaging: each map cell's elevation is the area-weighted\n"
    "mean of the DEM pixels it covers, and the formula is applied to those means.\n"
    "Errors (unreadable DEM, window outside the DEM, non-positive size, nodata in the window, flat\n"
    "terrain, unknown options) exit with code 2 and leave no output file behind.";

/// A problem with the user's input: reported on stderr, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::vector<std::string> statsFiles;
  std::string dem;
  std::string out;
  std::optional<PixelWindow> window;
  std::string windowText;
  std::optional<std::pair<int, int>> size;  // cols, rows
  std::string sizeText;
};

bool parseInt(const std::string& text, int& value) {
  if (text.empty()) return false;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end;
}

PixelWindow parseWindow(const std::string& text) {
  const std::vector<std::string> parts = mapcomm::splitFields(text, ',');
  PixelWindow w;
  if (parts.size() != 4 || !parseInt(parts[0], w.col) || !parseInt(parts[1], w.row) || !parseInt(parts[2], w.width) ||
      !parseInt(parts[3], w.height))
    throw UsageError("--window '" + text + "': expected four integers COL,ROW,WIDTH,HEIGHT, e.g. --window 0,0,128,128");
  if (w.width <= 0 || w.height <= 0)
    throw UsageError("--window '" + text + "': width and height must be positive");
  return w;
}

std::pair<int, int> parseSize(const std::string& text) {
  std::string lower = text;
  std::replace(lower.begin(), lower.end(), 'X', 'x');
  const std::vector<std::string> parts = mapcomm::splitFields(lower, 'x');
  int cols = 0;
  int rows = 0;
  if (parts.size() != 2 || !parseInt(parts[0], cols) || !parseInt(parts[1], rows))
    throw UsageError("--size '" + text + "': expected WIDTHxHEIGHT in cells, e.g. --size 256x256");
  if (cols <= 0 || rows <= 0) throw UsageError("--size '" + text + "': width and height must be positive");
  return {cols, rows};
}

Options parseArguments(int argc, char** argv) {
  Options options;
  CLI::App cli{kDescription, kTool};
  cli.footer(kFooter);
  cli.set_version_flag("--version", std::string(kTool) + " " + MAPCOMM_VERSION);
  auto* dem = cli.add_option("DEM", options.dem, "the DEM (band 1 of any raster GDAL reads)");
  auto* out = cli.add_option("--out,-o", options.out, "the map file to write (.png); its directory must exist");
  auto* window = cli.add_option("--window", options.windowText,
                                "C,R,W,H: use the DEM pixels of columns C..C+W-1 and rows R..R+H-1 (0-based, C,R = "
                                "top-left); default: the whole DEM");
  auto* size = cli.add_option("--size", options.sizeText,
                              "WxH: resample the window to W columns x H rows (at most the window's size); default: "
                              "the window's own size");
  cli.add_option("--stats", options.statsFiles,
                 "print size, fraction of cells <= 0.201 and <= 0.501, mean, min, max and the largest "
                 "4-connected region of cells under each threshold of these map files")
      ->excludes(dem)
      ->excludes(out)
      ->excludes(window)
      ->excludes(size);
  try {
    mapcomm::app::parseCommandLine(cli, argc, argv);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (!options.statsFiles.empty()) return options;
  if (options.dem.empty()) throw UsageError("no DEM given (see --help)");
  if (options.out.empty()) throw UsageError("no output given: add --out MAP.png");
  if (*window) options.window = parseWindow(options.windowText);
  if (*size) options.size = parseSize(options.sizeText);
  return options;
}

int printStats(const std::vector<std::string>& files) {
  for (std::size_t f = 0; f < files.size(); ++f) std::cout << (f > 0 ? "\n" : "") << mapStatistics(files[f]);
  return 0;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

int prepare(const Options& options) {
  // The output location first, so that a bad --out is reported before any work.
  const fs::path out(options.out);
  std::string extension = out.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension != ".png") throw UsageError("--out '" + options.out + "': the map file must be a .png file");
  const fs::path directory = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(directory))
    throw UsageError("--out '" + options.out + "': directory '" + directory.string() + "' does not exist");
  if (fs::is_directory(out)) throw UsageError("--out '" + options.out + "' is a directory");
  std::error_code ec;
  if (fs::exists(out) && fs::equivalent(out, fs::path(options.dem), ec))
    throw UsageError("--out '" + options.out + "' is the DEM itself");

  std::unique_ptr<DemReader> dem;
  try {
    dem = std::make_unique<DemReader>(options.dem);
  } catch (const DemError& error) {
    throw UsageError(error.what());
  }

  const PixelWindow window = options.window.value_or(PixelWindow{0, 0, dem->width(), dem->height()});
  if (window.col < 0 || window.row < 0 || static_cast<long long>(window.col) + window.width > dem->width() ||
      static_cast<long long>(window.row) + window.height > dem->height())
    throw UsageError("--window '" + options.windowText + "' lies outside the DEM '" + options.dem + "' (" +
                     std::to_string(dem->width()) + " x " + std::to_string(dem->height()) +
                     " pixels, columns 0.." + std::to_string(dem->width() - 1) + ", rows 0.." +
                     std::to_string(dem->height() - 1) + ")");
  const auto [cols, rows] = options.size.value_or(std::make_pair(window.width, window.height));
  if (cols > window.width || rows > window.height)
    throw UsageError("--size '" + options.sizeText + "' is larger than the window (" + std::to_string(window.width) +
                     " x " + std::to_string(window.height) +
                     " pixels): area averaging can only reduce the resolution");

  const PixelWindow region = requiredRegion(dem->width(), dem->height(), window, cols, rows);
  DemPatch patch;
  try {
    patch = dem->read(region);
  } catch (const DemError& error) {
    throw UsageError(error.what());
  }
  std::size_t nodata = 0;
  for (int r = window.row; r < window.row + window.height; ++r)
    for (int c = window.col; c < window.col + window.width; ++c)
      if (!patch.valid[static_cast<std::size_t>(r - region.row) * region.width + (c - region.col)]) ++nodata;
  if (nodata > 0)
    throw UsageError("DEM '" + options.dem + "': " + std::to_string(nodata) + " of the " +
                     std::to_string(static_cast<std::size_t>(window.width) * window.height) + " cells of the window " +
                     std::to_string(window.col) + "," + std::to_string(window.row) + "," +
                     std::to_string(window.width) + "," + std::to_string(window.height) + " are nodata" +
                     (dem->hasNoDataValue() ? " (nodata value " + number(dem->noDataValue()) + ")" : "") +
                     "; choose a --window without nodata");

  Normalised result;
  try {
    result = inclinationMap(patch, window, cols, rows);
  } catch (const FlatTerrainError& error) {
    throw UsageError("DEM '" + options.dem + "' (window " + std::to_string(window.col) + "," +
                     std::to_string(window.row) + "," + std::to_string(window.width) + "," +
                     std::to_string(window.height) + "): " + error.what());
  }

  const fs::path demPath(options.dem);
  const bool resampled = cols != window.width || rows != window.height;
  mapcomm::io::MapProvenance provenance;
  provenance.source.file = demPath.filename().string();
  if (fs::is_regular_file(demPath)) provenance.source.sha256 = mapcomm::io::toHex(mapcomm::io::sha256OfFile(options.dem));
  provenance.source.driver = dem->driverName();
  provenance.source.dataType = dem->dataTypeName();
  provenance.source.elevationUnit = dem->unitType().empty() ? "not stated in the file" : dem->unitType();
  provenance.source.width = dem->width();
  provenance.source.height = dem->height();
  provenance.windowCol = window.col;
  provenance.windowRow = window.row;
  provenance.windowWidth = window.width;
  provenance.windowHeight = window.height;
  provenance.cols = cols;
  provenance.rows = rows;
  provenance.resampling = resampled ? "area average: each map cell's elevation is the area-weighted mean of the DEM "
                                      "pixels under its rectangle, before the slope formula"
                                    : "none (native resolution)";
  provenance.formula = kFormula;
  provenance.border = kBorder;
  provenance.minZ = result.minZ;
  provenance.maxZ = result.maxZ;
  provenance.createdUtc = utcNow();
  provenance.tool = kTool;
  provenance.toolVersion = MAPCOMM_VERSION;
  mapcomm::io::saveMapWithProvenance(options.out, mapcomm::GridMap(mapcomm::GridShape{rows, cols}, std::move(result.map.values)),
                                     provenance);

  std::cout << "wrote " << options.out << " (" << cols << " x " << rows << " cells from window " << window.col << ","
            << window.row << "," << window.width << "," << window.height << " of " << demPath.filename().string()
            << "; min z = " << number(result.minZ) << ", max z = " << number(result.maxZ) << ") and "
            << options.out << ".provenance.yaml\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  mapcomm::app::setLog(kTool, mapcomm::app::LogLevel::Info);
  try {
    const Options options = parseArguments(argc, argv);
    if (!options.statsFiles.empty()) {
      try {
        return printStats(options.statsFiles);
      } catch (const std::exception& error) {
        throw UsageError(error.what());
      }
    }
    return prepare(options);
  } catch (const UsageError& error) {
    mapcomm::app::logError(error.what());
    return 2;
  } catch (const std::exception& error) {
    if (mapcomm::app::isMachineFailure(error)) return mapcomm::app::logFailure(error);
    mapcomm::app::logError(error.what());
    return 1;
  }
}
