// Scenario files: overrides, unknown keys and out-of-range values name the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "TinyScenario.hpp"
#include "mapcomm/io/Files.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm {
namespace {

class ScenarioLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("mapcomm-loader-" + std::to_string(::getpid()));
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string errorOf(const std::string& extra, const std::vector<std::string>& overrides = {}) {
    try {
      io::loadScenario(testing::writeTinyScenario(folder_, extra), overrides);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  }
  std::filesystem::path folder_;
};

TEST_F(ScenarioLoaderTest, LoadsAndAppliesOverrides) {
  const std::string path = testing::writeTinyScenario(folder_);
  const io::LoadedScenario a = io::loadScenario(path);
  EXPECT_EQ(a.scenario.actors.front().start, (Cell{30, 4}));
  EXPECT_EQ(a.map.shape().rows, 40);
  EXPECT_EQ(a.codebook().size(), 16);
  const io::LoadedScenario b = io::loadScenario(path, {"actor.noise_variance=1e-5", "actor.start=[31, 5]"});
  EXPECT_DOUBLE_EQ(b.scenario.actors.front().noiseVariance, 1e-5);
  EXPECT_EQ(b.scenario.actors.front().start, (Cell{31, 5}));
  EXPECT_NE(a.hash, b.hash);
  EXPECT_EQ(a.hash, io::loadScenario(path).hash);
  // planner.ties: its default keeps the hash of scenarios written before the key existed.
  EXPECT_EQ(io::loadScenario(path, {"planner.ties=dijkstra"}).hash, a.hash);
  const io::LoadedScenario c = io::loadScenario(path, {"planner.ties=cost-to-go"});
  EXPECT_EQ(c.scenario.planner.ties, PlannerTies::CostToGo);
  EXPECT_NE(c.hash, a.hash);
}

TEST_F(ScenarioLoaderTest, BadInputNamesTheKey) {
  EXPECT_NE(errorOf("colour: red\n").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.speed=3"}).find("unknown scenario key 'actor.speed'"), std::string::npos);
  EXPECT_NE(errorOf("", {"planner.epsilon=0.2"}).find("planner.epsilon"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.noise_variance=0"}).find("actor.noise_variance must be positive"), std::string::npos);
  EXPECT_NE(errorOf("", {"channel.noise_variance=-1"}).find("channel.noise_variance"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.start=[40, 0]"}).find("actor.start [40, 0] is off the map"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.goal=[10, 21]"}).find("actor.goal [10, 21] is impassable"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.window=[41, 41]"}).find("larger than the map"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.window=[4, 4]"}).find("odd"), std::string::npos);
  EXPECT_NE(errorOf("", {"sensor.window=[7, 7]"}).find("codebook"), std::string::npos);
  EXPECT_NE(errorOf("", {"sensor.horizon=400"}).find("sensor.path leaves the map"), std::string::npos);
  EXPECT_NE(errorOf("", {"actor.start=3"}).find("actor.start must be a pair"), std::string::npos);
  EXPECT_NE(errorOf("", {"map.file=missing.png"}).find("missing.png: map file does not exist"), std::string::npos);
  EXPECT_NE(errorOf("", {"templates=/nonexistent.txt"}).find("/nonexistent.txt"), std::string::npos);
  EXPECT_NE(errorOf("", {"bits.index=3"}).find("2^bits.index"), std::string::npos);
  EXPECT_NE(errorOf("", {"noequals"}).find("key=value"), std::string::npos);
  EXPECT_NE(errorOf("", {"planner.ties=fastest"}).find("planner.ties must be 'dijkstra' or 'cost-to-go', got 'fastest'"),
            std::string::npos);
}

// A missing input is io::FileNotFound (the Python module's FileNotFoundError), naming the file;
// a file that exists but is wrong is not.
TEST_F(ScenarioLoaderTest, MissingFilesAreFileNotFound) {
  const std::string path = testing::writeTinyScenario(folder_);
  const auto missing = [&](const std::string& scenario, const std::vector<std::string>& overrides) -> std::string {
    try {
      io::loadScenario(scenario, overrides);
    } catch (const io::FileNotFound& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("not FileNotFound: ") + e.what();
    }
    return "no error";
  };
  EXPECT_EQ(missing(path + ".gone", {}), path + ".gone: scenario file does not exist");
  EXPECT_NE(missing(path, {"map.file=missing.png"}).find("missing.png: map file does not exist"), std::string::npos);
  EXPECT_EQ(missing(path, {"templates=/nonexistent.txt"}), "/nonexistent.txt: template codebook file does not exist");
  EXPECT_NE(missing(path, {"actor.start=[40, 0]"}).find("not FileNotFound: "), std::string::npos);
}

// Regressions found by tests/fuzz/scenario_yaml: both used to escape without naming the file, the
// second after trying to allocate 16 GB of sensor positions.
TEST_F(ScenarioLoaderTest, NonScalarKeysAndHugeHorizonsNameTheFile) {
  const std::string file = (folder_ / "scenario.yaml").string();
  const std::string sequenceKey = errorOf("? [a, b]\n: 1\n");
  EXPECT_EQ(sequenceKey.rfind(file + ": a key is not a plain name", 0), 0u) << sequenceKey;
  const std::string nestedKey = errorOf("prior: {? {x: 1} : 2}\n");
  EXPECT_NE(nestedKey.find("a key under 'prior' is not a plain name"), std::string::npos) << nestedKey;
  const std::string horizon = errorOf("", {"sensor.horizon=2147483647"});
  EXPECT_EQ(horizon.rfind(file + ": sensor.horizon must be <= rows * cols = 1920", 0), 0u) << horizon;
  EXPECT_NE(errorOf("", {"sensor.horizon=1921"}).find("sensor.horizon must be <="), std::string::npos);
}

}  // namespace
}  // namespace mapcomm
