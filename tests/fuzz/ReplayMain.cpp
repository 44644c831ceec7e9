// Corpus replay without libFuzzer: feeds every file named on the command line (folders: every
// regular file in them, in name order) to the harness's LLVMFuzzerTestOneInput, once each. Linked
// with each harness in a normal (GCC) build so that ctest exercises every harness over its seed
// corpus; a harness check or a sanitizer then fails the test like a crash under libFuzzer would.
// With --expect FILE, each line of FILE, "NAME accepted" or "NAME rejected" (# comments), names a
// seed (file name) and its outcome (FuzzSupport.hpp, markAccepted()): an input without its line,
// a listed seed that is missing, or one with the other outcome fails the replay, so that a
// decoder refusing every input (or accepting every one) cannot pass. Exits 1 if no input was found (an empty corpus would test
// nothing) or an expectation failed, 2 on a bad argument.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "FuzzSupport.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  std::vector<std::filesystem::path> inputs;
  std::map<std::string, bool> expected;  // seed name -> accepted
  std::string expectFile;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--expect") {
      if (i + 1 == argc) {
        std::fprintf(stderr, "--expect needs a file\n");
        return 2;
      }
      expectFile = argv[++i];
      std::ifstream in(expectFile);
      if (!in) {
        std::fprintf(stderr, "--expect %s: cannot read the file\n", expectFile.c_str());
        return 2;
      }
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string name, outcome, extra;
        fields >> name >> outcome;
        if (name.empty() || (outcome != "accepted" && outcome != "rejected") || (fields >> extra)) {
          std::fprintf(stderr, "%s:%d: expected \"NAME accepted\" or \"NAME rejected\", got \"%s\"\n", expectFile.c_str(),
                       number, line.c_str());
          return 2;
        }
        expected[name] = outcome == "accepted";
      }
      continue;
    }
    const std::filesystem::path arg(argv[i]);
    if (std::filesystem::is_directory(arg)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(arg))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (std::filesystem::is_regular_file(arg)) {
      inputs.push_back(arg);
    } else {
      std::fprintf(stderr, "%s: no such file or folder\n", argv[i]);
      return 2;
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR_OR_FILE... (found no input)\n", argv[0]);
    return 1;
  }
  int accepted = 0, wrong = 0;
  for (const auto& path : inputs) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A copy of exactly the input's size, as libFuzzer passes it, so ASan sees reads past its end.
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    mapcomm::fuzz::lastInputAccepted() = false;
    LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
    const bool wasAccepted = mapcomm::fuzz::lastInputAccepted();
    accepted += wasAccepted ? 1 : 0;
    std::fprintf(stderr, "replay %s (%zu bytes): %s\n", path.string().c_str(), bytes.size(), wasAccepted ? "accepted" : "rejected");
    if (expectFile.empty()) continue;
    const auto expectation = expected.find(path.filename().string());
    if (expectation == expected.end()) {
      std::fprintf(stderr, "FAIL: %s is not in %s (give it its line)\n", path.string().c_str(), expectFile.c_str());
      ++wrong;
      continue;
    }
    if (expectation->second != wasAccepted) {
      std::fprintf(stderr, "FAIL: %s was %s, %s says %s\n", path.string().c_str(), wasAccepted ? "accepted" : "rejected",
                   expectFile.c_str(), expectation->second ? "accepted" : "rejected");
      ++wrong;
    }
    expected.erase(expectation);
  }
  for (const auto& [name, _] : expected) {
    std::fprintf(stderr, "FAIL: %s names the seed %s, which is not among the inputs\n", expectFile.c_str(), name.c_str());
    ++wrong;
  }
  std::printf("%zu inputs replayed (%d accepted), 0 crashes%s\n", inputs.size(), accepted,
              expectFile.empty() ? "" : wrong ? ", some outcomes not as expected" : ", every expected outcome");
  return wrong ? 1 : 0;
}
