// Writes the small test scenario (tests/support/TinyScenario.hpp) into the folder argv[1].
#include <iostream>

#include "TinyScenario.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mapcomm-write-tiny-scenario FOLDER\n";
    return 2;
  }
  std::cout << mapcomm::testing::writeTinyScenario(argv[1]) << std::endl;
  return 0;
}
