// mapcomm-simulate: the frameworks' step loop in one process (no DDS), the same agents and
// packets as the two-process run; for batch experiments and as the reference in tests.
//
// Exit codes: 0 reached the goal, 4 did not (step limit), 2 bad input, 130 stopped by
//             SIGINT/SIGTERM (the steps so far written), 6 the machine failed (app/ExitCodes.hpp:
//             a result file could not be written, out of memory).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/CommandLine.hpp"
#include "mapcomm/app/DecoderChoice.hpp"
#include "mapcomm/app/ExitCodes.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/app/Progress.hpp"
#include "mapcomm/app/StopSignal.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/io/Results.hpp"
#include "mapcomm/view/RunFiles.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

using namespace mapcomm;

int main(int argc, char** argv) {
  CLI::App cli{"mapcomm-simulate: run U, AS or FI in one process and write the results"};
  std::string scenarioFile, framework = "as", outDir, logLevel = "info";
  std::string seed = "1";
  std::vector<std::string> overrides;
  cli.add_option("scenario", scenarioFile, "scenario YAML file")->required();
  cli.add_option("--framework", framework, "u, as or fi");
  cli.add_option("--seed", seed, "random seed, 0..4294967295");
  cli.add_option("--out", outDir, "folder for the results")->required();
  cli.add_option("--set", overrides, "override a scenario key, e.g. --set actor.noise_variance=1e-5");
  cli.add_option("--log-level", logLevel, "error, warn, info or debug");
  app::setLog("mapcomm-simulate", app::LogLevel::Info);
  try {
    app::parseCommandLine(cli, argc, argv);
    app::setLog("mapcomm-simulate", app::parseLogLevel(logLevel));
    app::keepFreedMemory();
    app::installStopHandlers();  // SIGINT / SIGTERM: the steps so far are written, exit 130
    const std::uint32_t seedValue = app::parseSeed(seed);
    const Framework f = parseFramework(framework);
    io::checkOutputFolder(outDir);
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
      result = runInProcess(loaded.scenario, loaded.map, loaded.codebook(), f, seedValue,
                            app::decoderFactoryFor(loaded.scenario), observer, app::stopRequested);
    }
    const bool interrupted = app::stopRequested();
    for (StepRecord& step : result.steps)
      if (step.informed) step.cdrBytes = abstractionCdrBytes(step.packedBytes);  // what the same sample costs over DDS
    io::RunOutput output;
    output.summary = summarise(result.steps, f, seedValue, result.summary.reachedGoal,
                               result.summary.accumulatedCost);
    output.scenarioName = loaded.scenario.name;
    output.steps = result.steps;
    output.finalEstimate = std::move(result.finalEstimate);
    output.actorTraversed = result.actorTraversed;
    output.sensorPositions = result.sensorPositions;
    output.source = {&loaded, scenarioFile, overrides};
    const RunSummary summary = output.summary;
    view::writeRunOutput(outDir, loaded.map.shape(), std::move(output));
    std::cout << "mapcomm-simulate: " << (interrupted ? "interrupted, " : "") << toString(f) << " seed " << seedValue << ": " << summary.steps << " steps, "
              << (summary.reachedGoal ? "reached the goal" : "did NOT reach the goal") << ", cost "
              << summary.accumulatedCost << ", bits " << summary.bitsTotal << "; results in " << outDir
              << std::endl;
    if (interrupted) return 130;
    return summary.reachedGoal ? 0 : 4;
  } catch (const std::exception& e) {
    return app::logFailure(e);
  }
}
