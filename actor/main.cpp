// mapcomm-actor: the rover. Measures its window, sends its plan to the Sensor, fuses the
// Sensor's abstraction, replans and moves, one step at a time (the paper's Fig. 3), until it
// reaches the goal or its step limit. Continues uninformed if the Sensor is absent or silent.
//
// Exit codes: 0 done (goal reached), 4 done without reaching the goal (step limit),
//             2 bad input or refused peer, 130 stopped by SIGINT/SIGTERM (results written).
#include <chrono>
#include <iostream>
#include <random>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/DecoderChoice.hpp"
#include "mapcomm/app/LiveView.hpp"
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

constexpr milliseconds kPollInterval{200};

int run(const app::RunOptions& options) {
  const io::LoadedScenario loaded = io::loadScenario(options.scenarioFile, options.overrides);
  const Scenario& scenario = loaded.scenario;
  const GridShape grid = loaded.map.shape();
  ActorAgent actor(scenario, loaded.map, &loaded.codebook, options.framework, options.seed, app::decoderFactoryFor(scenario));
  std::unique_ptr<app::LiveView> view;
  if (options.viewPort) view = std::make_unique<app::LiveView>(options.viewPort, loaded, options.framework, options.seed, options.viewStepMs);
  const int horizon = scenario.sensor.horizon;
  const auto stepTimeout = duration_cast<milliseconds>(duration<double>(scenario.channel.timeoutSeconds));

  io::RunOutput output;
  output.scenarioName = scenario.name;
  int rejected = 0, timeouts = 0;

  // The Sensor's side of the conversation; none in U.
  std::unique_ptr<transport::DdsSession> session;
  bool sensorAlive = false;
  if (options.framework != Framework::Uninformed) {
    session = std::make_unique<transport::DdsSession>(
        transport::Role::Actor, transport::resolveDdsConfig({options.domain, options.profile, options.peers}));
    const transport::HandshakeResult hello = transport::handshake(
        *session, transport::makeHello("actor", scenario.name, loaded.hash, toString(options.framework), options.seed), duration_cast<milliseconds>(duration<double>(options.handshakeTimeoutSeconds)),
        app::stopRequested);
    rejected += hello.malformedHellos;
    if (hello.outcome == transport::HandshakeOutcome::Refused) {
      app::logError("refusing the Sensor: " + hello.refusal);
      return 2;
    }
    sensorAlive = hello.outcome == transport::HandshakeOutcome::Accepted;
    if (sensorAlive) {
      app::logInfo("Sensor found (scenario '" + hello.peer.scenarioName + "', framework " + hello.peer.framework + ")");
    } else if (hello.outcome == transport::HandshakeOutcome::NoPeer) {
      ++timeouts;
      app::logWarn("no Sensor answered within " + std::to_string(options.handshakeTimeoutSeconds) +
                   " s: continuing uninformed");
    }
  }

  while (!actor.done() && !app::stopRequested()) {
    const PlanPacket plan = actor.beginStep();
    std::size_t serialized = 0;
    if (sensorAlive && static_cast<int>(plan.step) < horizon) {
      session->sendPlan(plan);
      const auto deadline = steady_clock::now() + stepTimeout;
      bool applied = false;
      while (!applied && !app::stopRequested()) {
        const auto left = duration_cast<milliseconds>(deadline - steady_clock::now());
        if (left.count() <= 0) break;
        AbstractionPacket packet;
        // Short waits, so that a stop signal is noticed within kPollInterval.
        const transport::ReceiveStatus status = session->receiveAbstraction(packet, std::min(left, kPollInterval), grid);
        if (status.code == transport::ReceiveCode::Timeout) continue;
        if (!status.ok()) {
          ++rejected;
          app::logWarn("step " + std::to_string(plan.step) + ": rejected a malformed abstraction sample: " + status.error);
          continue;
        }
        if (auto rejection = actor.applyAbstraction(packet)) {
          ++rejected;
          app::logWarn("step " + std::to_string(plan.step) + ": rejected an abstraction: " + rejection->reason);
          continue;
        }
        applied = true;
        serialized = session->lastReceivedAbstractionBytes();
      }
      if (!applied && !app::stopRequested()) {
        ++timeouts;
        sensorAlive = false;
        app::logWarn("step " + std::to_string(plan.step) + ": no abstraction within " +
                     std::to_string(scenario.channel.timeoutSeconds) + " s: the Sensor is silent, continuing uninformed");
      }
    }
    StepRecord record = actor.endStep();
    record.serializedBytes = serialized;
    output.steps.push_back(record);
    if (view) view->publish(actor, plan, record);
    if (record.informed) output.sensorPositions.push_back(record.sensorPosition);
    app::logDebug("step " + std::to_string(record.step) + " at " + toString(record.actorPosition) +
                  (record.informed ? " theta " + std::to_string(record.theta) : std::string(" uninformed")));
  }
  if (sensorAlive) {
    session->sendPlan(actor.finishedPacket());  // tells the Sensor to stop early if it is still flying
    session->flush(milliseconds(2000));
  }

  const bool interrupted = app::stopRequested() && !actor.done();
  output.summary = summarise(output.steps, toString(options.framework), options.seed, actor.reachedGoal(), actor.accumulatedCost());
  output.summary.rejectedSamples = rejected;
  output.summary.sensorTimeouts = timeouts;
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
