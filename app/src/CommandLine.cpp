#include "mapcomm/app/CommandLine.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace mapcomm::app {

void parseCommandLine(CLI::App& cli, int argc, char** argv) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::exit(cli.exit(e));
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(e.what() + std::string(" (see --help)"));
  }
}

std::uint32_t parseSeed(const std::string& text) {
  unsigned long long value = 0;
  const char* end = text.data() + text.size();
  const auto [last, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || last != end || value > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("--seed must be an integer in " + std::string(kSeedRange) + ", got '" + text + "'");
  return static_cast<std::uint32_t>(value);
}

}  // namespace mapcomm::app
