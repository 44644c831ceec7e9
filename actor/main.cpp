// mapcomm-actor: the rover. Measures its window, sends its plan to the Sensor, fuses the
// Sensor's abstraction, replans and moves, one step at a time (the paper's Fig. 3), until it
// reaches the goal or its step limit. Continues uninformed if the Sensor is absent or silent.
// The exchange with the Sensor is stop-and-wait with resends (docs/protocol.md).
//
// Exit codes: 0 done (goal reached), 4 done without reaching the goal (step limit),
//             2 bad input or refused peer, 130 stopped by SIGINT/SIGTERM (results written).
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <iostream>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/DecoderChoice.hpp"
#include "mapcomm/app/LiveView.hpp"
#include "mapcomm/app/Progress.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/app/RunOptions.hpp"
#include "mapcomm/app/StopSignal.hpp"
#include "mapcomm/core/Agents.hpp"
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

// The Actor's side of the conversation with its Sensor.
class SensorLink {
 public:
  SensorLink(transport::DdsSession& session, const ChannelParams& channel, RunSummary& counters)
      : session_(session), resend_(toMilliseconds(channel.resendSeconds)), timeout_(toMilliseconds(channel.timeoutSeconds)),
        counters_(counters) {}

  /// Sends the plan (again every channel.resend) until the abstraction of its step arrives and
  /// `apply` accepts it, for at most channel.timeout. False if none came (or a stop request).
  template <typename Apply>
  bool exchange(const PlanFrame& frame, Apply apply) {
    const auto deadline = steady_clock::now() + timeout_;
    bool first = true;
    while (!app::stopRequested() && steady_clock::now() < deadline) {
      session_.sendPlan(frame);
      if (!first) ++counters_.planResends;
      first = false;
      const Wait wait{std::min(deadline, steady_clock::now() + resend_), app::stopRequested};
      AbstractionPacket packet;
      for (;;) {
        const transport::ReceiveStatus status = session_.receiveAbstraction(packet, wait);
        if (status.code == ReceiveCode::Timeout || status.code == ReceiveCode::Stopped) break;
        if (status.code == ReceiveCode::Malformed) {
          reject(frame.step, "a malformed abstraction sample: " + status.error);
        } else if (lastApplied_ && packet.step == *lastApplied_) {
          ++counters_.duplicateSamples;  // a resend of the abstraction we applied last: ignored
        } else if (packet.step < frame.step) {
          reject(frame.step, "an abstraction for the past step " + std::to_string(packet.step));
        } else if (packet.step > frame.step) {
          reject(frame.step, "an abstraction for the future step " + std::to_string(packet.step));
        } else if (auto rejection = apply(packet)) {
          reject(frame.step, "an abstraction: " + rejection->reason);
        } else {
          lastApplied_ = packet.step;
          return true;
        }
      }
    }
    return false;
  }

  /// Tells the Sensor it is no longer needed and waits (bounded) for its "bye".
  void farewell(const PlanFrame& frame) {
    exchange(frame, [&](const AbstractionPacket& packet) -> std::optional<Rejection> {
      if (packet.isBye()) return std::nullopt;
      return Rejection{"expected the Sensor's bye"};
    });
  }

 private:
  void reject(std::uint32_t step, const std::string& what) {
    ++counters_.rejectedSamples;
    app::logWarn("step " + std::to_string(step) + ": rejected " + what);
  }

  transport::DdsSession& session_;
  std::optional<std::uint32_t> lastApplied_;
  milliseconds resend_, timeout_;
  RunSummary& counters_;
};

int run(const app::RunOptions& options) {
  const io::LoadedScenario loaded = io::loadScenario(options.scenarioFile, options.overrides);
  const Scenario& scenario = loaded.scenario;
  const GridShape grid = loaded.map.shape();
  ActorAgent actor(scenario, loaded.map, &loaded.codebook, options.framework, options.seed, app::decoderFactoryFor(scenario));
  std::unique_ptr<app::LiveView> view;
  if (options.viewPort) view = std::make_unique<app::LiveView>(options.viewPort, loaded, options.framework, options.seed, options.viewStepMs);
  const std::uint32_t horizon = static_cast<std::uint32_t>(scenario.sensor.horizon);

  io::RunOutput output;
  output.scenarioName = scenario.name;
  RunSummary counters;

  // The Sensor's side of the conversation; none in U.
  std::unique_ptr<transport::DdsSession> session;
  std::unique_ptr<SensorLink> link;
  bool sensorAlive = false;
  std::optional<std::uint32_t> sensorSeed;
  if (options.framework != Framework::Uninformed) {
    session = std::make_unique<transport::DdsSession>(
        transport::Role::Actor, transport::resolveDdsConfig({options.domain, options.profile, options.peers, options.session, options.security}));
    const transport::HandshakeResult hello = transport::handshake(
        *session,
        transport::makeHello("actor", scenario.name, loaded.hash, toString(options.framework), options.seed, options.session),
        Wait::atMost(toMilliseconds(options.handshakeTimeoutSeconds), app::stopRequested));
    counters.rejectedSamples += hello.malformedHellos;
    if (hello.outcome == transport::HandshakeOutcome::Refused) {
      app::logError("refusing the Sensor: " + hello.refusal);
      return 2;
    }
    sensorAlive = hello.outcome == transport::HandshakeOutcome::Accepted;
    if (sensorAlive) {
      sensorSeed = hello.peer.seed;
      app::logInfo("Sensor found (scenario '" + hello.peer.scenarioName + "', framework " + hello.peer.framework +
                   ", session " + std::to_string(hello.session) + ")");
      if (options.waitForReaders > 1 &&
          !session->waitForReaders(options.waitForReaders, Wait::atMost(toMilliseconds(options.handshakeTimeoutSeconds), app::stopRequested)))
        app::logWarn("fewer than " + std::to_string(options.waitForReaders) + " readers of the plan topic matched; going on");
      link = std::make_unique<SensorLink>(*session, scenario.channel, counters);
    } else if (hello.outcome == transport::HandshakeOutcome::NoPeer) {
      ++counters.sensorTimeouts;
      app::logWarn("no Sensor answered within " + std::to_string(options.handshakeTimeoutSeconds) +
                   " s: continuing uninformed");
    }
  }

  // On a terminal only: mapcomm-run hands its own stderr over as --progress-fd (the Actor's
  // stderr is its log file there).
  std::FILE* progressStream = options.progressFd >= 0 ? ::fdopen(options.progressFd, "w") : stderr;
  app::Progress progress(progressStream);
  long long bitsSoFar = 0;
  while (!actor.done() && !app::stopRequested()) {
    if (sensorAlive && static_cast<std::uint32_t>(actor.step()) >= horizon) {
      link->farewell(actor.encodePlan(actor.finishedPacket()));  // past the Sensor's horizon
      sensorAlive = false;
    }
    const PlanPacket plan = actor.beginStep();
    std::size_t serialized = 0;
    if (sensorAlive && actor.exchangeDue()) {
      const bool applied = link->exchange(actor.encodePlan(plan), [&](const AbstractionPacket& packet) {
        return actor.applyAbstraction(packet);
      });
      if (applied) {
        serialized = session->lastReceivedAbstractionBytes();
      } else if (!app::stopRequested()) {
        ++counters.sensorTimeouts;
        sensorAlive = false;
        app::logWarn("step " + std::to_string(plan.step) + ": no abstraction within " +
                     std::to_string(scenario.channel.timeoutSeconds) + " s: the Sensor is silent, continuing uninformed");
      }
    }
    StepRecord record = actor.endStep();
    record.serializedBytes = serialized;
    output.steps.push_back(record);
    if (view) view->publish(actor, plan, record);
    bitsSoFar += record.bits;
    const Cell at = actor.position(), goal = actor.goal();
    progress.update(record.step, std::abs(at.row - goal.row) + std::abs(at.col - goal.col), bitsSoFar);
    if (record.informed) output.sensorPositions.push_back(record.sensorPosition);
    app::logDebug("step " + std::to_string(record.step) + " at " + toString(record.actorPosition) +
                  (record.informed ? " theta " + std::to_string(record.theta) : std::string(" uninformed")));
  }
  if (sensorAlive) link->farewell(actor.encodePlan(actor.finishedPacket()));  // the Sensor may stop early

  const bool interrupted = app::stopRequested() && !actor.done();
  output.summary = summarise(output.steps, toString(options.framework), options.seed, actor.reachedGoal(), actor.accumulatedCost());
  output.summary.rejectedSamples = counters.rejectedSamples;
  output.summary.duplicateSamples = counters.duplicateSamples;
  output.summary.planResends = counters.planResends;
  output.summary.sensorTimeouts = counters.sensorTimeouts;
  output.summary.foreignSamples = session ? session->foreignSamples() : 0;
  output.sensorSeed = sensorSeed;
  output.finalEstimate = actor.decoder().projectedMean();
  output.actorTraversed = actor.traversed();
  output.source = {&loaded, options.scenarioFile, options.overrides};
  io::writeRunOutput(options.outDir, grid, output);
  const RunSummary& s = output.summary;
  std::cout << "mapcomm-actor: " << (interrupted ? "interrupted" : "done") << ", framework " << s.framework << ", seed "
            << s.seed << ": " << s.steps << " steps, " << (s.reachedGoal ? "reached the goal" : "did NOT reach the goal")
            << ", cost " << s.accumulatedCost << ", bits " << s.bitsTotal << ", payload bytes " << s.payloadBytesTotal
            << ", messages " << s.messages << ", rejected " << s.rejectedSamples << ", sensor timeouts "
            << s.sensorTimeouts << "; results in " << options.outDir << std::endl;
  if (interrupted) return 130;
  return s.reachedGoal ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const app::RunOptions options = app::parseRunOptions(argc, argv, "mapcomm-actor");
    app::setLog("mapcomm-actor", app::parseLogLevel(options.logLevel));
    app::installStopHandlers();
    app::keepFreedMemory();
    return run(options);
  } catch (const std::exception& e) {
    app::setLog("mapcomm-actor", app::LogLevel::Error);
    app::logError(e.what());
    return 2;
  }
}
