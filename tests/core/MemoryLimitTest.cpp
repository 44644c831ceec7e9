// A map too large for the memory the process may use is refused before it is decoded, with the
// estimated need; the estimate is the per-cell figure times the cells.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TinyScenario.hpp"
#include "mapcomm/core/RunMemory.hpp"
#include "mapcomm/io/MapImage.hpp"
#include "mapcomm/io/MemoryLimit.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm {
namespace {

// A PNG signature and IHDR chunk claiming `rows` x `cols` pixels, and no image data.
void writePngHeader(const std::filesystem::path& file, std::uint32_t rows, std::uint32_t cols) {
  std::ofstream out(file, std::ios::binary);
  const unsigned char head[16] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  out.write(reinterpret_cast<const char*>(head), sizeof head);
  for (std::uint32_t v : {cols, rows}) {
    const unsigned char word[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                                   static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
    out.write(reinterpret_cast<const char*>(word), 4);
  }
  const unsigned char rest[9] = {16, 0, 0, 0, 0, 0, 0, 0, 0};  // depth, colour type, ..., CRC (unchecked)
  out.write(reinterpret_cast<const char*>(rest), sizeof rest);
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(MemoryLimitTest, EstimateIsBytesPerCellTimesCells) {
  EXPECT_EQ(estimatedRunBytes(GridShape{4096, 4096}), 4096ull * 4096ull * runBytesPerCell());
  EXPECT_LT(runBytesPerCell(), 100);  // the per-cell budget stays small
}

TEST(MemoryLimitTest, TooLargeForTheLimitNamesTheNeedAndTheLimit) {
  const io::MemoryLimit limit{1000000000ull, "RLIMIT_AS"};
  EXPECT_NO_THROW(io::checkMapFitsInMemory(GridShape{1000, 1000}, limit, "m.png"));
  const std::string message = errorOf([&] { io::checkMapFitsInMemory(GridShape{8192, 8192}, limit, "m.png"); });
  EXPECT_NE(message.find("m.png: a 8192 x 8192 map needs about"), std::string::npos) << message;
  EXPECT_NE(message.find("1.00 GB this process may use (RLIMIT_AS)"), std::string::npos) << message;
  EXPECT_NE(errorOf([&] { io::checkMapFitsInMemory(GridShape{50000, 50000}, io::MemoryLimit{UINT64_MAX, "none"}, "m.png"); })
                .find("2^31"),
            std::string::npos);
}

TEST(MemoryLimitTest, LoaderRefusesAHugeMapBeforeDecodingIt) {
  const auto folder = std::filesystem::temp_directory_path() / ("mapcomm-memory-" + std::to_string(::getpid()));
  const std::string scenario = testing::writeTinyScenario(folder);
  const auto huge = folder / "huge.png";
  writePngHeader(huge, 40000, 40000);  // 1.6e9 cells: more than this machine's memory
  ASSERT_EQ(io::pngSize(huge.string())->rows, 40000);
  const std::string message = errorOf([&] { io::loadScenario(scenario, {"map.file=" + huge.string()}); });
  std::filesystem::remove_all(folder);
  EXPECT_NE(message.find("a 40000 x 40000 map needs about"), std::string::npos) << message;
  EXPECT_NE(message.find("bytes per cell"), std::string::npos) << message;
}

}  // namespace
}  // namespace mapcomm
