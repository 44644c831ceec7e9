#pragma once
// Resuming mapcomm-sensor from its journal (--resume; docs/protocol.md, "Restart"): the answered
// plans replayed through a fresh SensorAgent's PlanResponder, which then holds the mirror, the
// noise stream and the last abstraction the killed Sensor had.
#include <optional>
#include <string>
#include <vector>

#include "mapcomm/core/PlanResponder.hpp"
#include "mapcomm/core/SensorAgent.hpp"
#include "mapcomm/io/Journal.hpp"
#include "mapcomm/io/Results.hpp"
#include "mapcomm/runtime/Counters.hpp"
#include "mapcomm/runtime/RunJournal.hpp"

namespace mapcomm::runtime {

/// What a resumed Sensor rebuilt from its journal.
struct SensorReplayed {
  std::optional<PairedRecord> paired;
  bool actorFinished = false;  // the Actor's finished plan had come
};

/// Replays the journal's answered plans through `responder` (and so its `sensor`) (docs/protocol.md, "Restart"): the same
/// plans in the same order give the same mirror, noise stream and abstractions, checked against
/// the CRC of each abstraction sent. Throws std::runtime_error naming the journal on any mismatch.
SensorReplayed replaySensorJournal(const io::JournalContents& journal, const std::string& path, PlanResponder& responder,
                const SensorAgent& sensor, std::vector<io::SensorStepRecord>& steps);

}  // namespace mapcomm::runtime
