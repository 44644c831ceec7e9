#include "JournalReplay.hpp"

#include <stdexcept>

namespace mapcomm::actor {

Replayed replay(const io::JournalContents& journal, const std::string& path, ActorAgent& actor, io::RunOutput& output,
                std::vector<int>& gapSteps, app::ActorCounters& counters) {
  Replayed out;
  for (std::size_t i = 0; i < journal.records.size(); ++i) {
    const io::JournalRecord& record = journal.records[i];
    const std::string what = path + ": record " + std::to_string(i + 1);
    switch (static_cast<app::ActorRecord>(record.type)) {
      case app::ActorRecord::Paired:
        out.paired = app::decodePairedRecord(record, what);
        break;
      case app::ActorRecord::Unpaired:
        out.unpaired = true;
        break;
      case app::ActorRecord::Step: {
        const app::ActorStepRecord step = app::decodeActorStepRecord(record, what);
        if (actor.done() || step.step != static_cast<std::uint32_t>(actor.step()))
          throw std::runtime_error(what + ": step " + std::to_string(step.step) + " out of order (the Actor is at step " +
                                   std::to_string(actor.step()) + ")");
        if (step.resync) actor.exchangeNow();
        actor.beginStep();
        if (step.applied) {
          if (auto rejection = actor.applyAbstraction(*step.applied))
            throw std::runtime_error(what + ": the journaled abstraction does not apply again: " + rejection->reason);
          out.lastApplied = step.applied->step;
        }
        StepRecord done = actor.endStep();
        done.cdrBytes = step.cdrBytes;
        if (done.informed) output.sensorPositions.push_back(done.sensorPosition);
        output.steps.push_back(done);
        if (step.withoutSensor) gapSteps.push_back(static_cast<int>(step.step));
        counters = step.counters;
        if (out.state != LinkStatus::Done)
          out.state = step.withoutSensor ? LinkStatus::Lost : step.applied ? LinkStatus::Paired : out.state;
        break;
      }
      case app::ActorRecord::Farewell:
        out.state = LinkStatus::Done;
        break;
      default:
        throw std::runtime_error(what + ": unknown record type " + std::to_string(record.type));
    }
  }
  if (out.unpaired && out.state != LinkStatus::Done) out.state = LinkStatus::None;
  return out;
}

}  // namespace mapcomm::actor
