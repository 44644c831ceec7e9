// mapcomm-sensor: the drone. Flies its known lawnmower path; each step it waits for the
// Actor's plan, updates its mirror of the Actor's estimate with the abstraction that plan
// acknowledges, selects the abstraction of its window (AS) or sends it at full resolution (FI),
// until its horizon T^S or the Actor finishes. Stop-and-wait with resends (docs/protocol.md).
//
// Exit codes: 0 done, 2 bad input or refused peer, 3 lost the Actor (no plan within
//             --peer-timeout), 130 stopped by SIGINT/SIGTERM (results written).
#include <chrono>
#include <iostream>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/app/RunOptions.hpp"
#include "mapcomm/app/StopSignal.hpp"
#include "mapcomm/core/Agents.hpp"
#include "mapcomm/core/RunSummary.hpp"
#include "mapcomm/io/Results.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/transport/DdsSession.hpp"
#include "mapcomm/transport/Handshake.hpp"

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

int run(const app::RunOptions& options) {
  if (options.framework == Framework::Uninformed)
    throw std::invalid_argument("--framework u runs no Sensor (start only mapcomm-actor)");
  io::checkOutputFolder(options.outDir);  // before any work: a bad --out must not cost a mission
  const io::LoadedScenario loaded = io::loadScenario(options.scenarioFile, options.overrides);
  const Scenario& scenario = loaded.scenario;
  SensorAgent sensor(scenario, loaded.map, loaded.codebook, options.framework, options.seed);
  transport::DdsSession session(transport::Role::Sensor,
                                transport::resolveDdsConfig({options.domain, options.profile, options.peers, options.session, options.security}));
  const transport::HelloInfo mine =
      transport::makeHello("sensor", scenario.name, loaded.hash, toString(options.framework), options.seed, options.session);
  SensorCounters counters;
  std::vector<io::SensorStepRecord> steps;
  const milliseconds handshakeTimeout = toMilliseconds(options.handshakeTimeoutSeconds);
  const transport::HandshakeResult hello =
      transport::handshake(session, mine, Wait::atMost(handshakeTimeout, app::stopRequested));
  counters.rejected += hello.malformedHellos;
  auto writeOutput = [&](bool lostActor) {
    io::writeSensorOutput(options.outDir, {mine.framework, options.seed, steps, counters.rejected, counters.duplicates,
                                           counters.resends, session.foreignSamples(), lostActor});
  };
  switch (hello.outcome) {
    case transport::HandshakeOutcome::Accepted:
      break;
    case transport::HandshakeOutcome::Refused:
      app::logError("refusing the Actor: " + hello.refusal);
      writeOutput(false);
      return 2;
    case transport::HandshakeOutcome::Stopped:
      writeOutput(false);
      return 130;
    case transport::HandshakeOutcome::NoPeer:
      writeOutput(true);
      app::logError("no Actor answered within " + formatNumber(options.handshakeTimeoutSeconds) + " s");
      return 3;
  }
  app::logInfo("Actor found (session " + std::to_string(hello.session) + "); flying " + std::to_string(sensor.horizon()) +
               " steps");
  if (options.waitForReaders > 1 && !session.waitForReaders(options.waitForReaders, Wait::atMost(handshakeTimeout, app::stopRequested)))
    app::logWarn("fewer than " + std::to_string(options.waitForReaders) + " readers of the abstraction topic matched; going on");

  const milliseconds peerTimeout = toMilliseconds(options.peerTimeoutSeconds);
  const milliseconds resend = toMilliseconds(scenario.channel.resendSeconds);
  const milliseconds farewellLinger = 4 * resend;  // after the finished plan: answer its resends
  const std::uint32_t horizon = static_cast<std::uint32_t>(sensor.horizon());
  std::optional<AbstractionPacket> answered; // the last abstraction sent, until acknowledged
  milliseconds backstop = 2 * resend;        // doubles after each unprompted resend
  auto resendAt = steady_clock::time_point::max();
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
    const transport::ReceiveStatus status = session.receivePlan(frame, Wait{std::min(resendAt, idleLimit), app::stopRequested});
    if (status.code == ReceiveCode::Stopped) break;
    if (status.code == ReceiveCode::Timeout) {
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
    if (plan.step < expected) {
      ++counters.rejected;
      app::logWarn("rejected a plan for the past step " + std::to_string(plan.step) + " (expected " +
                   std::to_string(expected) + ")");
      continue;
    }
    if (plan.step > expected || plan.step >= horizon) {
      ++counters.rejected;
      app::logWarn("rejected a plan for step " + std::to_string(plan.step) + ": expected step " + std::to_string(expected) +
                   " (horizon " + std::to_string(horizon) + ")");
      continue;
    }
    const AbstractionPacket packet = sensor.respond(plan);
    backstop = 2 * resend;
    sendAbstraction(packet);
    answered = packet;
    steps.push_back(io::SensorStepRecord{packet.step, sensor.positions()[packet.step], sensor.lastTheta(), packet.payload.size(),
                               session.lastSentAbstractionBytes(), sensor.lastEncoderMs(), sensor.lastCosts()});
  }
  writeOutput(lostActor && !actorFinished);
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
    app::logError(e.what());
    return 2;
  }
}
