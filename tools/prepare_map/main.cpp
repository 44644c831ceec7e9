// mapcomm-prepare-map: turns a DEM (any raster GDAL reads) into a map file of the project, the
// paper's normalised inclination (see Inclination.hpp for the formula, the border rule and the
// resampling), with a provenance file beside it. Also prints the statistics of map files.
//
// Exit codes: 0 success, 2 bad input or usage (nothing written), 1 an unexpected failure while
// writing (nothing left behind either).
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

#include "DemReader.hpp"
#include "Inclination.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/io/MapImage.hpp"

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

const char* kUsage =
    "usage: mapcomm-prepare-map DEM --out MAP.png [--window COL,ROW,WIDTH,HEIGHT] [--size WxH]\n"
    "       mapcomm-prepare-map --stats MAP.png [MAP.png ...]\n"
    "       mapcomm-prepare-map --help | --version\n"
    "\n"
    "Computes the normalised inclination map of a DEM (band 1 of any raster GDAL reads: GeoTIFF,\n"
    "16-bit PNG, netCDF, PDS, ...) and writes it as a 16-bit grayscale PNG (value = pixel / 65535,\n"
    "pixel row r, column c = cell [r, c], row 0 at the top), with MAP.png.provenance.yaml beside it.\n"
    "\n"
    "  z_j = sum over the 8 neighbours j' of |y_j - y_j'|,  x_j = (z_j - min z) / (max z - min z)\n"
    "\n"
    "  --out MAP.png      the map file to write (.png); its directory must exist\n"
    "  --window C,R,W,H   use the DEM pixels of columns C..C+W-1 and rows R..R+H-1 (0-based, C,R =\n"
    "                     top-left); default: the whole DEM. Edge cells of the window take their\n"
    "                     neighbours from the DEM around it; only neighbours outside the DEM drop.\n"
    "  --size WxH         resample the window to W columns x H rows (W <= window width, H <= window\n"
    "                     height): each map cell's elevation is the area-weighted mean of the DEM\n"
    "                     pixels it covers, and the formula is applied to those means.\n"
    "                     Default: the window's own size (native resolution).\n"
    "  --stats MAP.png    print size, fraction of cells <= 0.201 and <= 0.501, mean, min, max and\n"
    "                     the largest 4-connected region of cells under each threshold\n"
    "  --help, --version\n"
    "\n"
    "Errors (unreadable DEM, window outside the DEM, non-positive size, nodata in the window, flat\n"
    "terrain, unknown options) exit with code 2 and leave no output file behind.\n";

/// A problem with the user's input: reported on stderr, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  bool help = false;
  bool version = false;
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

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

PixelWindow parseWindow(const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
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
  const std::vector<std::string> parts = split(lower, 'x');
  int cols = 0;
  int rows = 0;
  if (parts.size() != 2 || !parseInt(parts[0], cols) || !parseInt(parts[1], rows))
    throw UsageError("--size '" + text + "': expected WIDTHxHEIGHT in cells, e.g. --size 256x256");
  if (cols <= 0 || rows <= 0) throw UsageError("--size '" + text + "': width and height must be positive");
  return {cols, rows};
}

Options parseArguments(int argc, char** argv) {
  Options options;
  bool statsMode = false;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") {
      for (++i; i < argc; ++i) positional.emplace_back(argv[i]);
      break;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      positional.push_back(arg);
      continue;
    }
    std::string name = arg;
    std::optional<std::string> inlineValue;
    if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = arg.substr(0, eq);
      inlineValue = arg.substr(eq + 1);
    }
    auto value = [&]() -> std::string {
      if (inlineValue) return *inlineValue;
      if (i + 1 >= argc) throw UsageError("option " + name + " needs a value");
      return argv[++i];
    };
    auto noValue = [&] {
      if (inlineValue) throw UsageError("option " + name + " takes no value ('" + arg + "')");
    };
    if (name == "--help" || name == "-h") {
      noValue();
      options.help = true;
    } else if (name == "--version") {
      noValue();
      options.version = true;
    } else if (name == "--stats") {
      statsMode = true;
      if (inlineValue) positional.push_back(*inlineValue);
    } else if (name == "--out" || name == "-o") {
      if (!options.out.empty()) throw UsageError("option --out given twice");
      options.out = value();
      if (options.out.empty()) throw UsageError("--out: the file name is empty");
    } else if (name == "--window") {
      if (options.window) throw UsageError("option --window given twice");
      options.windowText = value();
      options.window = parseWindow(options.windowText);
    } else if (name == "--size") {
      if (options.size) throw UsageError("option --size given twice");
      options.sizeText = value();
      options.size = parseSize(options.sizeText);
    } else {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
  }
  if (options.help || options.version) return options;
  if (statsMode) {
    if (!options.out.empty() || options.window || options.size)
      throw UsageError("--stats takes only map files; --out, --window and --size do not apply");
    if (positional.empty()) throw UsageError("--stats: no map file given");
    options.statsFiles = positional;
    return options;
  }
  if (positional.empty()) throw UsageError("no DEM given (see --help)");
  if (positional.size() > 1) throw UsageError("unexpected argument '" + positional[1] + "': give one DEM");
  options.dem = positional[0];
  if (options.out.empty()) throw UsageError("no output given: add --out MAP.png");
  return options;
}

// --- statistics ---------------------------------------------------------------------------------

/// Size of the largest 4-connected set of cells whose value is <= threshold.
int largestRegion(const mapcomm::GridMap& map, double threshold) {
  const auto& shape = map.shape();
  std::vector<char> seen(static_cast<std::size_t>(shape.cellCount()), 0);
  std::vector<int> stack;
  int best = 0;
  for (int start = 0; start < shape.cellCount(); ++start) {
    if (seen[start] || map.at(start) > threshold) continue;
    int size = 0;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      ++size;
      const mapcomm::Cell p = shape.cellAt(cell);
      const mapcomm::Cell next[4] = {{p.row - 1, p.col}, {p.row + 1, p.col}, {p.row, p.col - 1}, {p.row, p.col + 1}};
      for (const auto& n : next) {
        if (!shape.contains(n)) continue;
        const int k = shape.index(n);
        if (seen[k] || map.at(k) > threshold) continue;
        seen[k] = 1;
        stack.push_back(k);
      }
    }
    best = std::max(best, size);
  }
  return best;
}

int printStats(const std::vector<std::string>& files) {
  for (std::size_t f = 0; f < files.size(); ++f) {
    const mapcomm::GridMap map = mapcomm::io::loadMapImage(files[f]);  // throws with the file name
    const auto& values = map.values();
    const double cells = static_cast<double>(values.size());
    double sum = 0.0;
    for (double v : values) sum += v;
    auto fraction = [&](double t) {
      return static_cast<double>(std::count_if(values.begin(), values.end(), [t](double v) { return v <= t; })) / cells;
    };
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    std::ostringstream out;
    out << std::fixed << std::setprecision(4);
    if (f > 0) out << "\n";
    out << "map: " << files[f] << "\n"
        << "size: " << map.shape().cols << " x " << map.shape().rows << " (cols x rows)\n"
        << "cells: " << values.size() << "\n"
        << "fraction <= 0.201: " << fraction(0.201) << "\n"
        << "fraction <= 0.501: " << fraction(0.501) << "\n"
        << "mean: " << sum / cells << "\n"
        << "min: " << *lo << "\n"
        << "max: " << *hi << "\n"
        << "largest 4-connected region <= 0.201: " << largestRegion(map, 0.201) / cells << " of the cells\n"
        << "largest 4-connected region <= 0.501: " << largestRegion(map, 0.501) / cells << " of the cells\n";
    std::cout << out.str();
  }
  return 0;
}

// --- writing --------------------------------------------------------------------------------------

std::string yamlString(const std::string& text) {
  std::string quoted = "\"";
  for (char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      quoted += '\\';
      quoted += ch;
    } else if (u < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
      quoted += buffer;
    } else {
      quoted += ch;
    }
  }
  return quoted + "\"";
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

/// Removes the files it holds unless released: the temporaries of a write that did not finish.
struct Cleanup {
  std::vector<fs::path> files;
  ~Cleanup() {
    std::error_code ignored;
    for (const auto& file : files) fs::remove(file, ignored);
  }
};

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
  std::string sha256 = "null";
  if (fs::is_regular_file(demPath)) sha256 = yamlString(sha256OfFile(options.dem));
  const bool resampled = cols != window.width || rows != window.height;
  const std::string unit = dem->unitType();

  std::ostringstream yaml;
  yaml << "# Provenance of " << out.filename().string() << ", written by " << kTool << ".\n"
       << "map: " << yamlString(out.filename().string()) << "\n"
       << "map_encoding: \"16-bit grayscale PNG, value = pixel / 65535, pixel row r col c = cell [r, c], row 0 at "
          "the top\"\n"
       << "source:\n"
       << "  file: " << yamlString(demPath.filename().string()) << "\n"
       << "  sha256: " << sha256 << "\n"
       << "  driver: " << yamlString(dem->driverName()) << "\n"
       << "  band: 1\n"
       << "  data_type: " << yamlString(dem->dataTypeName()) << "\n"
       << "  elevation_unit: " << yamlString(unit.empty() ? "not stated in the file" : unit) << "\n"
       << "  width: " << dem->width() << "\n"
       << "  height: " << dem->height() << "\n"
       << "window:  # DEM pixels; col, row = top-left, 0-based, row 0 at the top\n"
       << "  col: " << window.col << "\n"
       << "  row: " << window.row << "\n"
       << "  width: " << window.width << "\n"
       << "  height: " << window.height << "\n"
       << "size:  # map cells\n"
       << "  width: " << cols << "\n"
       << "  height: " << rows << "\n"
       << "resampling: "
       << yamlString(resampled ? "area average: each map cell's elevation is the area-weighted mean of the DEM pixels "
                                 "under its rectangle, before the slope formula"
                               : "none (native resolution)")
       << "\n"
       << "formula: " << yamlString(kFormula) << "\n"
       << "border: " << yamlString(kBorder) << "\n"
       << "min_z: " << number(result.minZ) << "  # in the DEM's elevation unit\n"
       << "max_z: " << number(result.maxZ) << "\n"
       << "created_utc: " << yamlString(utcNow()) << "\n"
       << "tool: " << yamlString(kTool) << "\n"
       << "tool_version: " << yamlString(MAPCOMM_VERSION) << "\n";

  // Temporaries beside the outputs (same file system), renamed at the very end.
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  const fs::path provenance = fs::path(options.out + ".provenance.yaml");
  const fs::path mapTemporary = fs::path(options.out + suffix + ".png");
  const fs::path provenanceTemporary = fs::path(provenance.string() + suffix);
  Cleanup cleanup{{mapTemporary, fs::path(mapTemporary.string() + ".tmp.png"), provenanceTemporary}};

  mapcomm::io::saveMapImage(mapTemporary.string(),
                            mapcomm::GridMap(mapcomm::GridShape{rows, cols}, std::move(result.map.values)));
  {
    std::ofstream file(provenanceTemporary, std::ios::binary | std::ios::trunc);
    file << yaml.str();
    file.close();
    if (!file) throw std::runtime_error("'" + provenanceTemporary.string() + "': cannot write the provenance file");
  }
  fs::rename(provenanceTemporary, provenance);
  try {
    fs::rename(mapTemporary, out);
  } catch (...) {
    std::error_code ignored;
    fs::remove(provenance, ignored);
    throw;
  }

  std::cout << "wrote " << options.out << " (" << cols << " x " << rows << " cells from window " << window.col << ","
            << window.row << "," << window.width << "," << window.height << " of " << demPath.filename().string()
            << "; min z = " << number(result.minZ) << ", max z = " << number(result.maxZ) << ") and "
            << provenance.string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parseArguments(argc, argv);
    if (options.help) {
      std::cout << kUsage;
      return 0;
    }
    if (options.version) {
      std::cout << kTool << " " << MAPCOMM_VERSION << "\n";
      return 0;
    }
    if (!options.statsFiles.empty()) {
      try {
        return printStats(options.statsFiles);
      } catch (const std::exception& error) {
        throw UsageError(error.what());
      }
    }
    return prepare(options);
  } catch (const UsageError& error) {
    std::cerr << kTool << ": error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << kTool << ": error: " << error.what() << "\n";
    return 1;
  }
}
