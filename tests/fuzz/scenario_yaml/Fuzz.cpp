// Fuzzes the scenario loader with its --set overrides (common/io ScenarioLoader: loadScenario).
// Input: the scenario YAML, optionally followed by a line "--set" and then one "key=value"
// override per line. The YAML is written to scenario.yaml in a scratch folder that also holds the
// map the seeds name (map.png, 40 x 48, tests/support/TinyScenario.hpp) and a copy of the 15 x 15
// codebook (templates.txt). Inputs with '/' are skipped: they could name any file on the machine
// (a FIFO or /dev/zero would hang the harness, not find a bug in the loader).
// Checks: every failure is std::invalid_argument or std::runtime_error and names the scenario
// file (or the --set override); an accepted scenario is valid (positions on the map, windows
// equal to the codebook's) and loading it again gives the same hash.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "../FuzzSupport.hpp"
#include "TinyScenario.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace {

const std::filesystem::path& folder() {
  static const std::filesystem::path f = [] {
    const std::filesystem::path& scratch = mapcomm::fuzz::scratchFolder();
    mapcomm::testing::writeTinyScenario(scratch);  // map.png (and a scenario.yaml, overwritten per input)
    std::filesystem::copy_file(MAPCOMM_SOURCE_DIR "/scenarios/templates/sensor15x15-16.txt", scratch / "templates.txt",
                               std::filesystem::copy_options::overwrite_existing);
    return scratch;
  }();
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  folder();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  if (input.find('/') != std::string::npos) return 0;
  std::string yaml = input;
  std::vector<std::string> overrides;
  const std::size_t marker = input.find("\n--set\n");
  if (marker != std::string::npos) {
    yaml = input.substr(0, marker + 1);
    std::size_t start = marker + 7;
    while (start < input.size()) {
      std::size_t end = input.find('\n', start);
      if (end == std::string::npos) end = input.size();
      overrides.push_back(input.substr(start, end - start));
      start = end + 1;
    }
  }
  const std::string path = (folder() / "scenario.yaml").string();
  mapcomm::fuzz::writeBytes(path, yaml.data(), yaml.size());

  mapcomm::io::LoadedScenario loaded;
  try {
    loaded = mapcomm::io::loadScenario(path, overrides);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    FUZZ_CHECK(what.find(path) != std::string::npos || what.rfind("--set", 0) == 0);
    return 0;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    FUZZ_CHECK(what.find(folder().string()) != std::string::npos);
    return 0;
  }
  const mapcomm::Scenario& s = loaded.scenario;
  const mapcomm::GridShape& grid = loaded.map.shape();
  FUZZ_CHECK(grid.contains(s.actors.front().start) && grid.contains(s.actors.front().goal) && grid.contains(s.sensors.front().start));
  FUZZ_CHECK(s.sensors.front().window.rows == loaded.codebook().window().rows && s.sensors.front().window.cols == loaded.codebook().window().cols);
  FUZZ_CHECK(s.bits.value >= 1 && s.bits.value <= 16);
  FUZZ_CHECK(loaded.codebook().fullResolutionIndex() >= 0);
  FUZZ_CHECK(mapcomm::io::loadScenario(path, overrides).hash == loaded.hash);
  mapcomm::fuzz::markAccepted();
  return 0;
}
