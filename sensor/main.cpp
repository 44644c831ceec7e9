// mapcomm-sensor: the drone. Flies its known lawnmower path; each step it waits for the
// Actor's plan, updates its mirror of the Actor's estimate with the abstraction that plan
// acknowledges, selects the abstraction of its window (AS) or sends it at full resolution (FI),
// until its horizon T^S or the Actor finishes. Stop-and-wait with resends (docs/protocol.md).
// Journals every plan it answers in --out/sensor.journal; --resume replays it and re-pairs with
// its Actor ("Restart" in docs/protocol.md).
//
// Exit codes: 0 done, 2 bad input, refused peer or a journal of another run, 3 lost the Actor
//             (no plan within --peer-timeout), 130 stopped by SIGINT/SIGTERM (results written),
//             6 the machine failed (app/ExitCodes.hpp; --resume goes on).
#include <chrono>
#include <iostream>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/CrashPoint.hpp"
#include "mapcomm/app/ExitCodes.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/app/RunJournal.hpp"
#include "mapcomm/app/RunOptions.hpp"
#include "mapcomm/app/StopSignal.hpp"
#include "mapcomm/core/Agents.hpp"
#include "mapcomm/core/RunSummary.hpp"
#include "mapcomm/io/Results.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/transport/DdsSession.hpp"
#include "mapcomm/transport/Handshake.hpp"
#include "mapcomm/transport/WireCodec.hpp"

using namespace mapcomm;
using namespace std::chrono;

namespace {

using transport::ReceiveCode;
using transport::Wait;

milliseconds toMilliseconds(double seconds) { return duration_cast<milliseconds>(duration<double>(seconds)); }

struct SensorCounters {
  int rejected = 0;
  int duplicates = 0;
  int resends = 0;  // abstractions sent again (answering a resent plan, or the backstop)
};

// A plan after our last abstraction that does not acknowledge it: the Actor went on without it
// (we were silent or gone), so the next exchange that abstraction named (ASW) does not hold.
bool skippedOurLast(const std::optional<AbstractionPacket>& last, const PlanPacket& plan) {
  return last && plan.step > last->step && plan.ackedStep != last->step;
}

// What a resumed Sensor rebuilt from its journal.
struct Replayed {
  std::optional<app::PairedRecord> paired;
  std::optional<AbstractionPacket> answered;  // the last abstraction it sent (or was about to)
  bool actorFinished = false;                 // the Actor's finished plan had come
};

// Replays the journal's answered plans through `sensor` (docs/protocol.md, "Restart"): the same
// plans in the same order give the same mirror, noise stream and abstractions, checked against
// the CRC of each abstraction sent. Throws std::runtime_error naming the journal on any mismatch.
Replayed replay(const io::JournalContents& journal, const std::string& path, SensorAgent& sensor,
                std::vector<io::SensorStepRecord>& steps) {
  Replayed out;
  for (std::size_t i = 0; i < journal.records.size(); ++i) {
    const io::JournalRecord& record = journal.records[i];
    const std::string what = path + ": record " + std::to_string(i + 1);
    switch (static_cast<app::SensorRecord>(record.type)) {
      case app::SensorRecord::Paired:
        out.paired = app::decodePairedRecord(record, what);
        break;
      case app::SensorRecord::Answered: {
        const app::SensorAnsweredRecord answered = app::decodeSensorAnsweredRecord(record, what);
        PlanPacket plan;
        if (auto problem = sensor.decodePlan(answered.plan, plan))
          throw std::runtime_error(what + ": the journaled plan does not decode again: " + problem->reason);
        if ((plan.step < sensor.nextExchange() && !skippedOurLast(out.answered, plan)) ||
            plan.step >= static_cast<std::uint32_t>(sensor.horizon()) || !out.paired)
          throw std::runtime_error(what + ": a plan for step " + std::to_string(plan.step) + " out of order");
        const AbstractionPacket packet = sensor.respond(plan);
        if (app::payloadCrc(packet.payload) != answered.payloadCrc)
          throw std::runtime_error(what + ": replaying step " + std::to_string(plan.step) +
                                   " gave another abstraction than the one sent (another build or scenario files?)");
        const std::size_t serialized = transport::serializedSize(transport::toWire(out.paired->sessionId, packet));
        steps.push_back(io::SensorStepRecord{packet.step, sensor.positions()[packet.step], sensor.lastTheta(), packet.payload.size(),
                                   serialized, answered.encoderMs, sensor.lastCosts()});
        out.answered = packet;
        break;
      }
      case app::SensorRecord::Finished:
        out.actorFinished = true;
        break;
      default:
        throw std::runtime_error(what + ": unknown record type " + std::to_string(record.type));
    }
  }
  return out;
}

int run(const app::RunOptions& options) {
  if (options.framework == Framework::Uninformed)
    throw std::invalid_argument("--framework u runs no Sensor (start only mapcomm-actor)");
  io::checkOutputFolder(options.outDir);  // before any work: a bad --out must not cost a mission
  const io::LoadedScenario loaded = io::loadScenario(options.scenarioFile, options.overrides);
  const Scenario& scenario = loaded.scenario;
  app::logInfo("scenario " + scenario.name + ": " + std::to_string(loaded.map.shape().rows) + " x " +
               std::to_string(loaded.map.shape().cols) + " map, loaded in " + formatNumber(loaded.loadMs) +
               " ms (handshake hash " + formatNumber(loaded.hashMs) + " ms)");
  SensorAgent sensor(scenario, loaded.map, loaded.codebook, options.framework, options.seed);
  transport::HelloInfo mine =
      transport::makeHello("sensor", scenario.name, loaded.hash, toString(options.framework), options.seed, options.session);
  // The journal first, before any hello: a restart then always reuses the nonce the Actor saw.
  app::OpenedJournal journal = app::openRunJournal(
      options, io::JournalHeader{"sensor", loaded.hash, options.seed, mine.framework, options.session, mine.nonce});
  mine.nonce = journal.header.nonce;
  SensorCounters counters;
  std::vector<io::SensorStepRecord> steps;
  Replayed resumed;
  if (journal.resumed) {
    resumed = replay(*journal.resumed, journal.writer.path(), sensor, steps);
    mine.step = sensor.nextExchange();
    app::logInfo("replayed " + std::to_string(steps.size()) + " answered plans; next step " + std::to_string(mine.step));
  }
  auto writeOutput = [&](bool lostActor, int foreign) {
    io::writeSensorOutput(options.outDir, {mine.framework, options.seed, steps, counters.rejected, counters.duplicates,
                                           counters.resends, foreign, lostActor});
  };
  if (resumed.actorFinished) {  // the run was over: only the results were missing
    writeOutput(false, 0);
    std::cout << "mapcomm-sensor: done (resumed after the Actor's farewell), " << steps.size()
              << " abstractions sent; results in " << options.outDir << std::endl;
    return 0;
  }
  transport::DdsSession session(transport::Role::Sensor,
                                transport::resolveDdsConfig({options.domain, options.profile, options.peers, options.session, options.security}));
  const milliseconds handshakeTimeout = toMilliseconds(options.handshakeTimeoutSeconds);
  const std::uint32_t onlyPartner = resumed.paired ? resumed.paired->partnerNonce : 0;
  const transport::HandshakeResult hello =
      transport::handshake(session, mine, Wait::atMost(handshakeTimeout, app::stopRequested), onlyPartner);
  counters.rejected += hello.malformedHellos;
  switch (hello.outcome) {
    case transport::HandshakeOutcome::Accepted:
      break;
    case transport::HandshakeOutcome::Refused:
      app::logError("refusing the Actor: " + hello.refusal);
      writeOutput(false, session.foreignSamples());
      return 2;
    case transport::HandshakeOutcome::Stopped:
      writeOutput(false, session.foreignSamples());
      return 130;
    case transport::HandshakeOutcome::NoPeer:
      writeOutput(true, session.foreignSamples());
      app::logError("no Actor answered within " + formatNumber(options.handshakeTimeoutSeconds) + " s" +
                    (resumed.paired ? " (the one this run was paired with)" : ""));
      return 3;
  }
  app::crashPoint("handshake");
  if (!resumed.paired)
    journal.writer.append(static_cast<std::uint8_t>(app::SensorRecord::Paired),
                          app::encodeRecord(app::PairedRecord{hello.peer.nonce, hello.session, hello.peer.seed}));
  app::logInfo("Actor found (session " + std::to_string(hello.session) + "); flying " + std::to_string(sensor.horizon()) +
               " steps" + (journal.resumed ? ", resuming at step " + std::to_string(mine.step) : std::string()));
  if (options.waitForReaders > 1 && !session.waitForReaders(options.waitForReaders, Wait::atMost(handshakeTimeout, app::stopRequested)))
    app::logWarn("fewer than " + std::to_string(options.waitForReaders) + " readers of the abstraction topic matched; going on");

  const milliseconds peerTimeout = toMilliseconds(options.peerTimeoutSeconds);
  const milliseconds resend = toMilliseconds(scenario.channel.resendSeconds);
  const milliseconds farewellLinger = 4 * resend;  // after the finished plan: answer its resends
  const milliseconds watchPeriod = 2 * resend;     // while no plan comes: how often to look for a restarted Actor
  const std::uint32_t horizon = static_cast<std::uint32_t>(sensor.horizon());
  transport::PartnerWatch watch(session, hello.mine, hello.peer.nonce, hello.session, hello.peerKey);
  std::optional<AbstractionPacket> answered = resumed.answered;  // the last abstraction sent, until acknowledged
  milliseconds backstop = 2 * resend;        // doubles after each unprompted resend
  auto resendAt = steady_clock::time_point::max();  // armed by a send (not by a replay)
  auto lastPlan = steady_clock::now();
  bool lostActor = false, actorFinished = false;
  auto sendAbstraction = [&](const AbstractionPacket& packet) {
    session.sendAbstraction(packet);
    resendAt = steady_clock::now() + backstop;
  };
  while (!app::stopRequested()) {
    PlanFrame frame;
    // After the Actor's finished plan, linger only to answer its resends (our bye may be lost).
    const auto idleLimit = lastPlan + (actorFinished ? farewellLinger : peerTimeout);
    const auto until = std::min({resendAt, idleLimit, steady_clock::now() + watchPeriod});
    const transport::ReceiveStatus status = session.receivePlan(frame, Wait{until, app::stopRequested});
    if (status.code == ReceiveCode::Stopped) break;
    if (status.code == ReceiveCode::Timeout) {
      if (!actorFinished && watch.poll(Wait::atMost(watchPeriod, app::stopRequested))) {
        app::logInfo("the Actor is back (a restarted Actor, at step " + std::to_string(watch.partnerStep()) + ")");
        lastPlan = steady_clock::now();
        continue;
      }
      if (steady_clock::now() >= idleLimit) {
        lostActor = !actorFinished;
        break;
      }
      if (answered && steady_clock::now() >= resendAt) {  // no plan acknowledged it: resend, less often each time
        ++counters.resends;
        backstop *= 2;
        sendAbstraction(*answered);
      }
      continue;
    }
    PlanPacket plan;
    std::optional<Rejection> problem;
    if (status.code == ReceiveCode::Malformed) problem = Rejection{status.error};
    else problem = sensor.decodePlan(frame, plan);
    if (problem) {
      ++counters.rejected;
      app::logWarn("rejected a plan: " + problem->reason);
      continue;
    }
    lastPlan = steady_clock::now();
    if (plan.finished) {
      if (!actorFinished) journal.writer.append(static_cast<std::uint8_t>(app::SensorRecord::Finished), {});
      session.sendAbstraction(AbstractionPacket{plan.step, {}});  // bye; again for every resent finished plan
      actorFinished = true;
      answered.reset();
      continue;
    }
    if (actorFinished) continue;
    if (answered && plan.step == answered->step) {  // our abstraction was lost: send it again as it was
      ++counters.duplicates;
      ++counters.resends;
      sendAbstraction(*answered);
      continue;
    }
    const std::uint32_t expected = sensor.nextExchange();
    if (plan.step < expected && !skippedOurLast(answered, plan)) {
      ++counters.rejected;
      app::logWarn("rejected a plan for the past step " + std::to_string(plan.step) + " (expected " +
                   std::to_string(expected) + ")");
      continue;
    }
    if (plan.step >= horizon) {
      ++counters.rejected;
      app::logWarn("rejected a plan for step " + std::to_string(plan.step) + ": beyond the horizon " + std::to_string(horizon));
      continue;
    }
    if (plan.step != expected)  // the Actor went on without us (we were silent or gone): join it there
      app::logInfo("the Actor is at step " + std::to_string(plan.step) + " (expected " + std::to_string(expected) +
                   "): it went on without the Sensor; answering from there");
    const AbstractionPacket packet = sensor.respond(plan);
    // Durable before it is sent: a restarted Sensor must know every abstraction the Actor may hold.
    journal.writer.append(static_cast<std::uint8_t>(app::SensorRecord::Answered),
                          app::encodeRecord(app::SensorAnsweredRecord{frame, sensor.lastEncoderMs(), app::payloadCrc(packet.payload)}));
    app::crashPoint("step", packet.step);
    backstop = 2 * resend;
    sendAbstraction(packet);
    app::crashPoint("sent", packet.step);
    answered = packet;
    steps.push_back(io::SensorStepRecord{packet.step, sensor.positions()[packet.step], sensor.lastTheta(), packet.payload.size(),
                               session.lastSentAbstractionBytes(), sensor.lastEncoderMs(), sensor.lastCosts()});
    app::logDebug("answered step " + std::to_string(packet.step) + " theta " + std::to_string(sensor.lastTheta()));
  }
  counters.rejected += watch.malformedHellos();
  writeOutput(lostActor && !actorFinished, session.foreignSamples());
  app::logInfo("journal: " + app::journalCost(journal.writer));
  if (app::stopRequested()) {
    std::cout << "mapcomm-sensor: interrupted after " << steps.size() << " abstractions" << std::endl;
    return 130;
  }
  if (lostActor && !actorFinished) {
    app::logError("lost the Actor: no plan for step " + std::to_string(sensor.nextExchange()) + " within " +
                  formatNumber(options.peerTimeoutSeconds) + " s");
    return 3;
  }
  std::cout << "mapcomm-sensor: done, framework " << mine.framework << ", seed " << options.seed << ": " << steps.size()
            << " abstractions sent, rejected " << counters.rejected << ", resent " << counters.resends << "; results in "
            << options.outDir << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const app::RunOptions options = app::parseRunOptions(argc, argv, "mapcomm-sensor");
    app::setLog("mapcomm-sensor", app::parseLogLevel(options.logLevel));
    app::installStopHandlers();
    app::keepFreedMemory();
    return run(options);
  } catch (const std::exception& e) {
    app::setLog("mapcomm-sensor", app::LogLevel::Error);
    return app::logFailure(e, "once there is room, the same command with --resume finishes the run from its journal");
  }
}
