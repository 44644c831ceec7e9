// mapcomm-sensor: the drone. Flies its known lawnmower path; each step it waits for the
// Actor's plan, updates its mirror of the Actor's estimate, selects the abstraction of its
// window (AS) or sends it at full resolution (FI), until its horizon T^S or the Actor finishes.
//
// Exit codes: 0 done, 2 bad input or refused peer, 3 lost the Actor (no plan within
//             --peer-timeout), 130 stopped by SIGINT/SIGTERM (results written).
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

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

constexpr milliseconds kPollInterval{200};

struct SensorStep {
  std::uint32_t step;
  Cell position;
  int theta;
  std::size_t payloadBytes;
  std::size_t serializedBytes;
  double encoderMs;
  std::vector<double> costs;
};

void writeSensorOutput(const std::string& folder, const std::vector<SensorStep>& steps, int rejected, bool lostActor,
                       const std::string& framework, std::uint32_t seed) {
  std::filesystem::create_directories(folder);
  std::ostringstream csv;
  csv << std::setprecision(10) << "step,sensor_row,sensor_col,theta,payload_bytes,serialized_bytes,encoder_ms,costs\n";
  std::vector<double> encoder;
  for (const SensorStep& s : steps) {
    csv << s.step << ',' << s.position.row << ',' << s.position.col << ',' << s.theta << ',' << s.payloadBytes << ','
        << s.serializedBytes << ',' << s.encoderMs << ',';
    for (std::size_t i = 0; i < s.costs.size(); ++i) csv << (i ? ";" : "") << s.costs[i];
    csv << '\n';
    encoder.push_back(s.encoderMs);
  }
  io::writeFileAtomically((std::filesystem::path(folder) / "sensor_steps.csv").string(), csv.str());
  const Percentiles p = percentiles(encoder);
  std::ostringstream json;
  json << std::setprecision(10) << "{\n  \"framework\": \"" << framework << "\",\n  \"seed\": " << seed
       << ",\n  \"messages_sent\": " << steps.size() << ",\n  \"rejected_samples\": " << rejected
       << ",\n  \"lost_actor\": " << (lostActor ? "true" : "false") << ",\n  \"encoder_ms\": {\"p50\": " << p.p50
       << ", \"p99\": " << p.p99 << "}\n}\n";
  io::writeFileAtomically((std::filesystem::path(folder) / "sensor_summary.json").string(), json.str());
}

int run(const app::RunOptions& options) {
  if (options.framework == Framework::Uninformed)
    throw std::invalid_argument("--framework u runs no Sensor (start only mapcomm-actor)");
  const io::LoadedScenario loaded = io::loadScenario(options.scenarioFile, options.overrides);
  const Scenario& scenario = loaded.scenario;
  const GridShape grid = loaded.map.shape();
  SensorAgent sensor(scenario, loaded.map, loaded.codebook, options.framework, options.seed);
  transport::DdsSession session(transport::Role::Sensor,
                                transport::resolveDdsConfig({options.domain, options.profile, options.peers}));
  const transport::HelloInfo mine =
      transport::makeHello("sensor", scenario.name, loaded.hash, toString(options.framework), options.seed);
  int rejected = 0;
  std::vector<SensorStep> steps;
  const transport::HandshakeResult hello = transport::handshake(
      session, mine, duration_cast<milliseconds>(duration<double>(options.handshakeTimeoutSeconds)), app::stopRequested);
  rejected += hello.malformedHellos;
  switch (hello.outcome) {
    case transport::HandshakeOutcome::Accepted:
      break;
    case transport::HandshakeOutcome::Refused:
      app::logError("refusing the Actor: " + hello.refusal);
      writeSensorOutput(options.outDir, steps, rejected, false, mine.framework, options.seed);
      return 2;
    case transport::HandshakeOutcome::Stopped:
      writeSensorOutput(options.outDir, steps, rejected, false, mine.framework, options.seed);
      return 130;
    case transport::HandshakeOutcome::NoPeer:
      writeSensorOutput(options.outDir, steps, rejected, true, mine.framework, options.seed);
      app::logError("no Actor answered within " + std::to_string(options.handshakeTimeoutSeconds) + " s");
      return 3;
  }
  app::logInfo("Actor found; flying " + std::to_string(sensor.horizon()) + " steps");

  const auto peerTimeout = duration_cast<milliseconds>(duration<double>(options.peerTimeoutSeconds));
  std::uint32_t expected = 0;
  bool lostActor = false, actorFinished = false;
  auto lastPlan = steady_clock::now();
  while (expected < static_cast<std::uint32_t>(sensor.horizon()) && !app::stopRequested()) {
    PlanPacket plan;
    // Short waits, so that a stop signal is noticed within kPollInterval.
    const transport::ReceiveStatus status = session.receivePlan(plan, grid, kPollInterval);
    if (status.code == transport::ReceiveCode::Timeout) {
      if (steady_clock::now() - lastPlan > peerTimeout) {
        lostActor = true;
        break;
      }
      continue;
    }
    lastPlan = steady_clock::now();
    if (!status.ok()) {
      ++rejected;
      app::logWarn("rejected a malformed plan sample: " + status.error);
      continue;
    }
    if (plan.finished) {
      actorFinished = true;
      break;
    }
    if (auto problem = sensor.checkPlan(plan, expected)) {
      ++rejected;
      app::logWarn("rejected a plan: " + problem->reason);
      continue;
    }
    const AbstractionPacket packet = sensor.respond(plan);
    session.sendAbstraction(packet);
    steps.push_back(SensorStep{packet.step, packet.sensorPosition, sensor.lastTheta(), packet.payload.size(),
                               session.lastSentAbstractionBytes(), sensor.lastEncoderMs(), sensor.lastCosts()});
    ++expected;
  }
  session.flush(milliseconds(2000));
  writeSensorOutput(options.outDir, steps, rejected, lostActor, mine.framework, options.seed);
  if (app::stopRequested()) {
    std::cout << "mapcomm-sensor: interrupted after " << steps.size() << " abstractions" << std::endl;
    return 130;
  }
  if (lostActor) {
    app::logError("lost the Actor: no plan for step " + std::to_string(expected) + " within " +
                  std::to_string(options.peerTimeoutSeconds) + " s");
    return 3;
  }
  std::cout << "mapcomm-sensor: done, framework " << mine.framework << ", seed " << options.seed << ": " << steps.size()
            << " abstractions sent" << (actorFinished ? " (the Actor finished first)" : "") << ", rejected " << rejected
            << "; results in " << options.outDir << std::endl;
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
    app::logError(e.what());
    return 2;
  }
}
