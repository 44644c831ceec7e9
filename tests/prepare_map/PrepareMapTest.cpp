// Tests of mapcomm-prepare-map.
//  - Inclination: the formula against a brute-force computation on random grids (whole grid,
//    windows with neighbours from the surrounding DEM, nodata neighbours, area averaging).
//  - The built executable (MAPCOMM_PREPARE_MAP_EXE) on small GeoTIFFs and 16-bit PNGs written
//    here with GDAL: output values, provenance, and every error path (exit code 2, no output).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gdal.h>

#include "DemReader.hpp"
#include "Inclination.hpp"
#include "mapcomm/io/MapImage.hpp"
#include "mapcomm/io/Sha256.hpp"

namespace fs = std::filesystem;
using namespace mapcomm::prepare_map;

namespace {

// --- brute force reference ----------------------------------------------------------------------

// z of every cell: over all cells of the grid, those at Chebyshev distance exactly 1.
std::vector<double> bruteForceZ(const std::vector<double>& y, int rows, int cols) {
  std::vector<double> z(y.size(), 0.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      for (int r2 = 0; r2 < rows; ++r2)
        for (int c2 = 0; c2 < cols; ++c2)
          if (std::max(std::abs(r - r2), std::abs(c - c2)) == 1)
            z[r * cols + c] += std::fabs(y[r * cols + c] - y[r2 * cols + c2]);
  return z;
}

std::vector<double> crop(const std::vector<double>& v, int cols, const PixelWindow& w) {
  std::vector<double> out;
  for (int r = w.row; r < w.row + w.height; ++r)
    for (int c = w.col; c < w.col + w.width; ++c) out.push_back(v[r * cols + c]);
  return out;
}

std::vector<double> bruteForceNormalise(const std::vector<double>& z) {
  const double lo = *std::min_element(z.begin(), z.end());
  const double hi = *std::max_element(z.begin(), z.end());
  std::vector<double> x;
  for (double v : z) x.push_back((v - lo) / (hi - lo));
  return x;
}

// Means of k x k blocks (rows and cols divisible by k).
std::vector<double> blockMeans(const std::vector<double>& y, int rows, int cols, int k) {
  std::vector<double> out;
  for (int r = 0; r < rows; r += k)
    for (int c = 0; c < cols; c += k) {
      double sum = 0.0;
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) sum += y[(r + i) * cols + c + j];
      out.push_back(sum / (k * k));
    }
  return out;
}

std::vector<double> randomElevations(std::mt19937& rng, int count, double lo = 100.0, double hi = 900.0) {
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(static_cast<std::size_t>(count));
  for (double& x : v) x = d(rng);
  return v;
}

DemPatch wholePatch(const std::vector<double>& y, int rows, int cols) {
  DemPatch p;
  p.demWidth = cols;
  p.demHeight = rows;
  p.region = PixelWindow{0, 0, cols, rows};
  p.elevation = y;
  return p;
}

// --- the formula --------------------------------------------------------------------------------

TEST(PrepareMapInclination, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(20240601);
  const std::vector<std::pair<int, int>> shapes = {{1, 2}, {2, 1}, {2, 2}, {3, 3}, {1, 9}, {7, 1}, {5, 8}, {13, 11}, {32, 17}};
  for (const auto& [rows, cols] : shapes) {
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> y = randomElevations(rng, rows * cols);
      const Grid z = neighbourDifferenceSums(Grid{rows, cols, y});
      const std::vector<double> expected = bruteForceZ(y, rows, cols);
      ASSERT_EQ(z.rows, rows);
      ASSERT_EQ(z.cols, cols);
      for (std::size_t i = 0; i < expected.size(); ++i)
        ASSERT_NEAR(z.values[i], expected[i], 1e-9) << rows << "x" << cols << " cell " << i;

      const auto [lo, hi] = std::minmax_element(expected.begin(), expected.end());
      if (*hi - *lo < 1e-9) {  // two cells: both sums are the same single difference
        EXPECT_THROW(normalise(z), FlatTerrainError) << rows << "x" << cols;
        continue;
      }
      const Normalised n = normalise(z);
      const std::vector<double> x = bruteForceNormalise(expected);
      EXPECT_NEAR(n.minZ, *std::min_element(expected.begin(), expected.end()), 1e-9);
      EXPECT_NEAR(n.maxZ, *std::max_element(expected.begin(), expected.end()), 1e-9);
      for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(n.map.values[i], x[i], 1e-12);
      EXPECT_DOUBLE_EQ(*std::min_element(n.map.values.begin(), n.map.values.end()), 0.0);
      EXPECT_DOUBLE_EQ(*std::max_element(n.map.values.begin(), n.map.values.end()), 1.0);
    }
  }
}

TEST(PrepareMapInclination, NativeMapOfWholeDemIsThePlainFormula) {
  std::mt19937 rng(7);
  const int rows = 9, cols = 14;
  const std::vector<double> y = randomElevations(rng, rows * cols);
  const Normalised n = inclinationMap(wholePatch(y, rows, cols), PixelWindow{0, 0, cols, rows}, cols, rows);
  const std::vector<double> x = bruteForceNormalise(bruteForceZ(y, rows, cols));
  ASSERT_EQ(n.map.values.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(n.map.values[i], x[i], 1e-12);
}

TEST(PrepareMapInclination, WindowTakesNeighboursFromTheSurroundingDem) {
  std::mt19937 rng(11);
  const int rows = 12, cols = 15;
  const std::vector<double> y = randomElevations(rng, rows * cols);
  const std::vector<double> zFull = bruteForceZ(y, rows, cols);
  // Interior windows, windows touching one or two DEM borders, and the whole DEM.
  const std::vector<PixelWindow> windows = {{3, 2, 6, 5}, {0, 0, 5, 4}, {10, 7, 5, 5}, {0, 4, 15, 3}, {0, 0, 15, 12}};
  for (const PixelWindow& w : windows) {
    const PixelWindow region = requiredRegion(cols, rows, w, w.width, w.height);
    DemPatch patch;
    patch.demWidth = cols;
    patch.demHeight = rows;
    patch.region = region;
    patch.elevation = crop(y, cols, region);
    const Normalised n = inclinationMap(patch, w, w.width, w.height);
    const std::vector<double> zWindow = crop(zFull, cols, w);
    const std::vector<double> x = bruteForceNormalise(zWindow);
    EXPECT_NEAR(n.minZ, *std::min_element(zWindow.begin(), zWindow.end()), 1e-9);
    EXPECT_NEAR(n.maxZ, *std::max_element(zWindow.begin(), zWindow.end()), 1e-9);
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(n.map.values[i], x[i], 1e-12) << "window " << w.col;
  }
}

TEST(PrepareMapInclination, RequiredRegionIsWindowPlusOneCellClipped) {
  EXPECT_EQ(requiredRegion(20, 10, PixelWindow{3, 2, 6, 5}, 6, 5), (PixelWindow{2, 1, 8, 7}));
  EXPECT_EQ(requiredRegion(20, 10, PixelWindow{0, 0, 20, 10}, 20, 10), (PixelWindow{0, 0, 20, 10}));
  EXPECT_EQ(requiredRegion(20, 10, PixelWindow{4, 2, 8, 6}, 4, 3), (PixelWindow{2, 0, 12, 10}));
  EXPECT_THROW(requiredRegion(20, 10, PixelWindow{15, 0, 6, 5}, 6, 5), std::invalid_argument);
}

TEST(PrepareMapInclination, NodataNeighboursAreDroppedAndNodataInsideIsRefused) {
  std::mt19937 rng(5);
  const int rows = 6, cols = 7;
  std::vector<double> y = randomElevations(rng, rows * cols);
  const PixelWindow w{2, 2, 3, 2};
  DemPatch patch = wholePatch(y, rows, cols);
  patch.valid.assign(y.size(), true);
  patch.valid[1 * cols + 1] = false;  // diagonal neighbour of window cell [2, 2]
  patch.elevation[1 * cols + 1] = -1e30;
  const Normalised n = inclinationMap(patch, w, w.width, w.height);
  // Brute force: same, with the nodata cell's contribution removed from cell [2, 2].
  std::vector<double> z = crop(bruteForceZ(y, rows, cols), cols, w);
  z[0] -= std::fabs(y[2 * cols + 2] - y[1 * cols + 1]);
  const std::vector<double> x = bruteForceNormalise(z);
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(n.map.values[i], x[i], 1e-12);

  patch.valid[3 * cols + 3] = false;  // inside the window
  EXPECT_THROW(inclinationMap(patch, w, w.width, w.height), std::invalid_argument);
}

TEST(PrepareMapInclination, FlatTerrainIsAnError) {
  const std::vector<double> y(20, 321.5);
  EXPECT_THROW(inclinationMap(wholePatch(y, 4, 5), PixelWindow{0, 0, 5, 4}, 5, 4), FlatTerrainError);
  EXPECT_THROW(normalise(Grid{1, 1, {0.0}}), FlatTerrainError);
}

TEST(PrepareMapInclination, AreaAverageOfIntegerBlocks) {
  std::mt19937 rng(3);
  const int rows = 8, cols = 12;
  const std::vector<double> y = randomElevations(rng, rows * cols);
  const Lattice lattice = areaAverage(wholePatch(y, rows, cols), PixelWindow{0, 0, cols, rows}, 4, 2);
  ASSERT_EQ(lattice.elevation.rows, 4);
  ASSERT_EQ(lattice.elevation.cols, 6);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) {
      double sum = 0.0;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) sum += y[(4 * r + i) * cols + 3 * c + j];
      EXPECT_TRUE(lattice.usable[(r + 1) * 6 + c + 1]);
      EXPECT_NEAR(lattice.elevation.at(r + 1, c + 1), sum / 12.0, 1e-9);
    }
  // The ring outside the DEM is not usable.
  for (int c = 0; c < 6; ++c) {
    EXPECT_FALSE(lattice.usable[c]);
    EXPECT_FALSE(lattice.usable[3 * 6 + c]);
  }
}

TEST(PrepareMapInclination, AreaAverageWithFractionalCells) {
  // One row of three pixels a, b, c averaged into two cells of 1.5 pixels each.
  DemPatch patch = wholePatch({1.0, 4.0, 10.0}, 1, 3);
  const Lattice lattice = areaAverage(patch, PixelWindow{0, 0, 3, 1}, 2, 1);
  EXPECT_NEAR(lattice.elevation.at(1, 1), (1.0 + 0.5 * 4.0) / 1.5, 1e-12);
  EXPECT_NEAR(lattice.elevation.at(1, 2), (0.5 * 4.0 + 10.0) / 1.5, 1e-12);
  EXPECT_THROW(areaAverage(patch, PixelWindow{0, 0, 3, 1}, 4, 1), std::invalid_argument);  // no upsampling
}

TEST(PrepareMapInclination, ResampledWindowUsesNeighbourCellsOfTheSameLattice) {
  std::mt19937 rng(13);
  const int rows = 10, cols = 12;
  const std::vector<double> y = randomElevations(rng, rows * cols);
  // 2 x 2 blocks aligned with the window; the DEM is 6 x 5 blocks, the window blocks 1..4 x 1..3.
  const PixelWindow w{2, 2, 8, 6};
  const PixelWindow region = requiredRegion(cols, rows, w, 4, 3);
  DemPatch patch;
  patch.demWidth = cols;
  patch.demHeight = rows;
  patch.region = region;
  patch.elevation = crop(y, cols, region);
  const Normalised n = inclinationMap(patch, w, 4, 3);
  const std::vector<double> coarse = blockMeans(y, rows, cols, 2);
  const std::vector<double> x = bruteForceNormalise(crop(bruteForceZ(coarse, 5, 6), 6, PixelWindow{1, 1, 4, 3}));
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(n.map.values[i], x[i], 1e-12);
}

// --- the executable -----------------------------------------------------------------------------

struct RunResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

RunResult run(const std::vector<std::string>& args) {
  std::string command = quote(MAPCOMM_PREPARE_MAP_EXE);
  for (const auto& a : args) command += " " + quote(a);
  command += " 2>&1";
  RunResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t got = 0;
  while ((got = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), got);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class PrepareMapTool : public ::testing::Test {
 protected:
  void SetUp() override {
    GDALAllRegister();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("mapcomm_prepare_map_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes a Float32 GeoTIFF (or, with driver "PNG", a UInt16 PNG via a MEM copy).
  std::string writeDem(const std::string& name, const std::vector<double>& y, int rows, int cols,
                       const char* driverName = "GTiff", const double* noData = nullptr) {
    const std::string file = path(name);
    const bool png = std::string(driverName) == "PNG";
    GDALDriverH driver = GDALGetDriverByName(png ? "MEM" : driverName);
    EXPECT_NE(driver, nullptr);
    GDALDatasetH ds = GDALCreate(driver, png ? "" : file.c_str(), cols, rows, 1, png ? GDT_UInt16 : GDT_Float32, nullptr);
    EXPECT_NE(ds, nullptr);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    if (noData != nullptr) GDALSetRasterNoDataValue(band, *noData);
    std::vector<double> copy = y;
    EXPECT_EQ(GDALRasterIO(band, GF_Write, 0, 0, cols, rows, copy.data(), cols, rows, GDT_Float64, 0, 0), CE_None);
    if (png) {
      GDALDatasetH out = GDALCreateCopy(GDALGetDriverByName("PNG"), file.c_str(), ds, FALSE, nullptr, nullptr, nullptr);
      EXPECT_NE(out, nullptr);
      GDALClose(out);
    }
    GDALClose(ds);
    return file;
  }

  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static std::string readFile(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  void expectValues(const std::string& map, const std::vector<double>& expected, int rows, int cols) {
    const mapcomm::GridMap loaded = mapcomm::io::loadMapImage(map);
    ASSERT_EQ(loaded.shape().rows, rows);
    ASSERT_EQ(loaded.shape().cols, cols);
    for (std::size_t i = 0; i < expected.size(); ++i)
      ASSERT_NEAR(loaded.at(static_cast<int>(i)), expected[i], 0.5 / 65535.0 + 1e-9) << "cell " << i;
  }

  // The failure contract: exit code 2, a message containing `fragment`, nothing new in the directory.
  void expectRefused(const std::vector<std::string>& args, const std::string& fragment) {
    const std::vector<std::string> before = listing();
    const RunResult r = run(args);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << "message: " << r.output;
    EXPECT_EQ(listing(), before) << r.output;
  }

  fs::path dir_;
};

TEST_F(PrepareMapTool, WindowOfGeoTiffMatchesBruteForce) {
  std::mt19937 rng(42);
  const int rows = 10, cols = 12;
  const std::vector<double> y = randomElevations(rng, rows * cols, 200.0, 260.0);
  const std::string dem = writeDem("dem.tif", y, rows, cols);
  const PixelWindow w{2, 3, 6, 5};
  const RunResult r = run({dem, "--out", path("map.png"), "--window", "2,3,6,5"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // Float32 storage: the reference uses the same rounded elevations.
  std::vector<double> stored;
  for (double v : y) stored.push_back(static_cast<float>(v));
  const std::vector<double> z = crop(bruteForceZ(stored, rows, cols), cols, w);
  expectValues(path("map.png"), bruteForceNormalise(z), w.height, w.width);

  const std::string provenance = readFile(path("map.png.provenance.yaml"));
  EXPECT_NE(provenance.find("file: \"dem.tif\""), std::string::npos) << provenance;
  EXPECT_NE(provenance.find("sha256: \"" + mapcomm::io::toHex(mapcomm::io::sha256OfFile(dem)) + "\""), std::string::npos) << provenance;
  EXPECT_NE(provenance.find("  col: 2\n  row: 3\n  width: 6\n  height: 5\n"), std::string::npos) << provenance;
  EXPECT_NE(provenance.find("formula:"), std::string::npos);
  EXPECT_NE(provenance.find("min_z:"), std::string::npos);
  EXPECT_NE(provenance.find("max_z:"), std::string::npos);
  EXPECT_NE(provenance.find("created_utc:"), std::string::npos);
  EXPECT_NE(provenance.find("tool_version:"), std::string::npos);
  EXPECT_EQ(listing(), (std::vector<std::string>{"dem.tif", "map.png", "map.png.provenance.yaml"}));
}

TEST_F(PrepareMapTool, SizeAveragesBlocksBeforeTheFormula) {
  std::mt19937 rng(43);
  const int rows = 10, cols = 12;
  const std::vector<double> y = randomElevations(rng, rows * cols, 0.0, 50.0);
  const std::string dem = writeDem("dem.tif", y, rows, cols);
  const RunResult r = run({dem, "--out", path("map.png"), "--size", "6x5"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::vector<double> stored;
  for (double v : y) stored.push_back(static_cast<float>(v));
  const std::vector<double> coarse = blockMeans(stored, rows, cols, 2);
  expectValues(path("map.png"), bruteForceNormalise(bruteForceZ(coarse, 5, 6)), 5, 6);
  EXPECT_NE(readFile(path("map.png.provenance.yaml")).find("area average"), std::string::npos);
}

TEST_F(PrepareMapTool, ReadsSixteenBitPng) {
  std::mt19937 rng(44);
  const int rows = 7, cols = 9;
  std::vector<double> y = randomElevations(rng, rows * cols, 0.0, 60000.0);
  for (double& v : y) v = std::round(v);
  const std::string dem = writeDem("dem.png", y, rows, cols, "PNG");
  const RunResult r = run({dem, "--out", path("map.png")});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectValues(path("map.png"), bruteForceNormalise(bruteForceZ(y, rows, cols)), rows, cols);
}

TEST_F(PrepareMapTool, FlatDemIsRefusedAndWritesNothing) {
  const std::string dem = writeDem("flat.tif", std::vector<double>(40, 1234.0), 5, 8);
  expectRefused({dem, "--out", path("map.png")}, "flat");
  EXPECT_FALSE(fs::exists(path("map.png")));
  EXPECT_FALSE(fs::exists(path("map.png.provenance.yaml")));
}

TEST_F(PrepareMapTool, FailureLeavesAnExistingOutputUntouched) {
  const std::string dem = writeDem("flat.tif", std::vector<double>(40, 1234.0), 5, 8);
  { std::ofstream(path("map.png")) << "previous"; }
  expectRefused({dem, "--out", path("map.png")}, "flat");
  EXPECT_EQ(readFile(path("map.png")), "previous");
}

TEST_F(PrepareMapTool, WindowOutsideTheDemIsRefused) {
  std::mt19937 rng(45);
  const std::string dem = writeDem("dem.tif", randomElevations(rng, 40), 5, 8);
  expectRefused({dem, "--out", path("map.png"), "--window", "4,0,5,5"}, "--window '4,0,5,5'");
  expectRefused({dem, "--out", path("map.png"), "--window", "-1,0,2,2"}, "outside the DEM");
  expectRefused({dem, "--out", path("map.png"), "--window", "0,0,0,3"}, "positive");
  expectRefused({dem, "--out", path("map.png"), "--window", "1,2,3"}, "--window '1,2,3'");
}

TEST_F(PrepareMapTool, BadSizeIsRefused) {
  std::mt19937 rng(46);
  const std::string dem = writeDem("dem.tif", randomElevations(rng, 40), 5, 8);
  expectRefused({dem, "--out", path("map.png"), "--size", "0x4"}, "--size '0x4'");
  expectRefused({dem, "--out", path("map.png"), "--size", "-2x4"}, "positive");
  expectRefused({dem, "--out", path("map.png"), "--size", "4by4"}, "--size '4by4'");
  expectRefused({dem, "--out", path("map.png"), "--size", "16x4"}, "larger than the window");
}

TEST_F(PrepareMapTool, UnreadableOrMissingDemIsRefused) {
  { std::ofstream(path("garbage.tif")) << "this is not a raster\n"; }
  expectRefused({path("garbage.tif"), "--out", path("map.png")}, "garbage.tif");
  expectRefused({path("missing.tif"), "--out", path("map.png")}, "missing.tif");
}

TEST_F(PrepareMapTool, NodataInTheWindowIsRefusedWithTheCount) {
  std::mt19937 rng(47);
  std::vector<double> y = randomElevations(rng, 48);
  const double noData = -9999.0;
  y[9] = y[10] = y[20] = noData;  // cells [1,1], [1,2], [2,4] of a 6 x 8 DEM (rows x cols)
  const std::string dem = writeDem("dem.tif", y, 6, 8, "GTiff", &noData);
  expectRefused({dem, "--out", path("map.png")}, "3 of the 48 cells");
  // A window clear of nodata whose neighbour ring touches it works (the nodata neighbours drop):
  // window cells [2..5, 5..7]; the nodata cell [2,4] neighbours window cells [2,5] and [3,5].
  const RunResult r = run({dem, "--out", path("map.png"), "--window", "5,2,3,4"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::vector<double> stored;  // Float32 storage, as the tool reads it
  for (double v : y) stored.push_back(static_cast<float>(v));
  std::vector<double> z = crop(bruteForceZ(stored, 6, 8), 8, PixelWindow{5, 2, 3, 4});
  z[0] -= std::fabs(stored[2 * 8 + 5] - stored[2 * 8 + 4]);  // [2,5]: window row 0, col 0
  z[3] -= std::fabs(stored[3 * 8 + 5] - stored[2 * 8 + 4]);  // [3,5]: window row 1, col 0
  expectValues(path("map.png"), bruteForceNormalise(z), 4, 3);
}

TEST_F(PrepareMapTool, UsageErrors) {
  std::mt19937 rng(48);
  const std::string dem = writeDem("dem.tif", randomElevations(rng, 40), 5, 8);
  expectRefused({dem, "--out", path("map.png"), "--frobnicate"}, "--frobnicate");
  expectRefused({dem}, "--out");
  expectRefused({"--out", path("map.png")}, "no DEM");
  expectRefused({dem, "--out", path("map.tif")}, ".png");
  expectRefused({dem, "--out", path("nowhere/map.png")}, "does not exist");
  const RunResult help = run({"--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("mapcomm-prepare-map DEM --out MAP.png"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--window"), std::string::npos) << help.output;
}

TEST_F(PrepareMapTool, StatsOfAMap) {
  // 2 x 2 map with values 0, 0.2, 0.5, 1 (exact in 16 bits: 0, 13107, 32767.5 -> 32768, 65535).
  mapcomm::io::saveMapImage(path("m.png"), mapcomm::GridMap(mapcomm::GridShape{2, 2}, {0.0, 0.2, 0.5, 1.0}));
  const RunResult r = run({"--stats", path("m.png")});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("size: 2 x 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fraction <= 0.201: 0.5000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fraction <= 0.501: 0.7500"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mean: 0.4250"), std::string::npos) << r.output;
  expectRefused({"--stats", path("absent.png")}, "absent.png");
}

}  // namespace
