// Map files: 16-bit maps load silently and save atomically; an 8-bit map loads with a warning
// that names the file and the lost precision.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "mapcomm/io/Files.hpp"
#include "mapcomm/io/MapImage.hpp"

namespace mapcomm {
namespace {

struct CapturedWarnings {
  std::vector<std::string> messages;
  CapturedWarnings() {
    io::setWarningHandler([this](const std::string& m) { messages.push_back(m); });
  }
  ~CapturedWarnings() {
    io::setWarningHandler([](const std::string&) {});
  }
};

TEST(MapImage, EightBitMapLoadsWithAWarningNamingTheFile) {
  const std::string file = std::string(MAPCOMM_SOURCE_DIR) + "/tests/fuzz/map_png/corpus/gray8-3x4.png";
  CapturedWarnings warnings;
  const GridMap map = io::loadMapImage(file);
  EXPECT_EQ(map.shape().cellCount(), 12);
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find(file), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("8-bit"), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("precision"), std::string::npos) << warnings.messages[0];
}

TEST(MapImage, SixteenBitMapRoundTripsSilentlyAndLeavesNoTemporary) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mapcomm-mapimage-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "m.png").string();
  const GridMap map(GridShape{2, 3}, {0.0, 0.25, 0.5, 0.75, 1.0, 1.0 / 65535.0});
  CapturedWarnings warnings;
  io::saveMapImage(file, map);
  const GridMap back = io::loadMapImage(file);
  EXPECT_TRUE(warnings.messages.empty());
  ASSERT_EQ(back.values().size(), map.values().size());
  for (std::size_t i = 0; i < map.values().size(); ++i) EXPECT_NEAR(back.values()[i], map.values()[i], 0.5 / 65535.0) << i;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  std::filesystem::remove_all(dir);
}

TEST(OutputFolder, UnwritableFolderIsRefusedNamingTheFlag) {
  try {
    io::checkOutputFolder("/proc/mapcomm-unwritable/x", "--out");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--out '/proc/mapcomm-unwritable/x'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mapcomm
