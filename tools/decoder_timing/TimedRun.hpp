#pragma once
// One (horizon, decoder) run of mapcomm-decoder-timing in a forked child process, killed
// (SIGKILL) when it exceeds its time limit; progress on stderr (updated in place on a terminal).
#include <cstdint>
#include <optional>
#include <string>

#include "TimingCsv.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm::decoder_timing {

/// Runs the AS loop of `loaded` (whose `decoder` key names the decoder) with `seed`. Returns its
/// row (status "ok", or "timeout" with the completed steps' statistics), or nothing (with a
/// message on stderr) if the child failed.
std::optional<Row> runTimed(const io::LoadedScenario& loaded, std::uint64_t seed, double timeoutSeconds);

/// `value` with `digits` decimals: the progress lines' and the summary table's format.
std::string fixed(double value, int digits);

}  // namespace mapcomm::decoder_timing
