// mapcomm-simulate: the frameworks' step loop in one process (no DDS), the same agents and
// packets as the two-process run; for batch experiments and as the reference in tests.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/DecoderChoice.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/app/Progress.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/io/Results.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/transport/WireCodec.hpp"

using namespace mapcomm;

int main(int argc, char** argv) {
  CLI::App cli{"mapcomm-simulate: run U, AS or FI in one process and write the results"};
  std::string scenarioFile, framework = "as", outDir, logLevel = "info";
  long long seed = 1;
  std::vector<std::string> overrides;
  cli.add_option("scenario", scenarioFile, "scenario YAML file")->required();
  cli.add_option("--framework", framework, "u, as or fi");
  cli.add_option("--seed", seed, "random seed, 0..4294967295");
  cli.add_option("--out", outDir, "folder for the results")->required();
  cli.add_option("--set", overrides, "override a scenario key, e.g. --set actor.noise_variance=1e-5");
  cli.add_option("--log-level", logLevel, "error, warn, info or debug");
  CLI11_PARSE(cli, argc, argv);
  try {
    app::setLog("mapcomm-simulate", app::parseLogLevel(logLevel));
    app::keepFreedMemory();
    if (seed < 0 || seed > 4294967295LL) throw std::invalid_argument("--seed must be in 0..4294967295");
    const Framework f = parseFramework(framework);
    const io::LoadedScenario loaded = io::loadScenario(scenarioFile, overrides);
    InProcessResult result;
    {
      app::Progress progress;  // on a terminal only
      long long bits = 0;
      const StepObserver observer = [&](ActorAgent& actor, const PlanPacket&, const StepRecord& step) {
        bits += step.bits;
        const Cell at = actor.position(), goal = actor.goal();
        progress.update(step.step, std::abs(at.row - goal.row) + std::abs(at.col - goal.col), bits);
      };
      result = runInProcess(loaded.scenario, loaded.map, loaded.codebook, f, static_cast<std::uint64_t>(seed),
                            app::decoderFactoryFor(loaded.scenario), observer);
    }
    for (StepRecord& step : result.steps) {
      if (!step.informed) continue;
      msg::Abstraction sample;
      sample.payload(std::vector<std::uint8_t>(step.payloadBytes));
      step.serializedBytes = transport::serializedSize(sample);  // what the same sample costs over DDS
    }
    io::RunOutput output;
    output.summary = summarise(result.steps, toString(f), static_cast<std::uint64_t>(seed), result.summary.reachedGoal,
                               result.summary.accumulatedCost);
    output.scenarioName = loaded.scenario.name;
    output.steps = result.steps;
    output.finalEstimate = result.finalEstimate;
    output.actorTraversed = result.actorTraversed;
    output.sensorPositions = result.sensorPositions;
    output.source = {&loaded, scenarioFile, overrides};
    io::writeRunOutput(outDir, loaded.map.shape(), output);
    std::cout << "mapcomm-simulate: " << toString(f) << " seed " << seed << ": " << output.summary.steps << " steps, "
              << (output.summary.reachedGoal ? "reached the goal" : "did NOT reach the goal") << ", cost "
              << output.summary.accumulatedCost << ", bits " << output.summary.bitsTotal << "; results in " << outDir
              << std::endl;
    return output.summary.reachedGoal ? 0 : 4;
  } catch (const std::exception& e) {
    app::logError(e.what());
    return 2;
  }
}
