#pragma once
// What every program's command line shares: CLI11's errors as exit code 2, and the checks of the
// arguments several programs take (--seed). The flags' meanings are in each program's --help.
#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace mapcomm::app {

/// Parses argv into `cli`. --help prints the usage and exits 0; any parse error (an unknown flag,
/// a missing or malformed value) throws std::invalid_argument with CLI11's message, which names
/// the argument, followed by " (see --help)".
void parseCommandLine(CLI::App& cli, int argc, char** argv);

inline constexpr const char* kSeedRange = "0..4294967295";

/// --seed as typed: a decimal integer in 0..4294967295, else std::invalid_argument quoting the
/// text as it was typed (so 99999999999999999999999 is reported as such).
std::uint32_t parseSeed(const std::string& text);

}  // namespace mapcomm::app
