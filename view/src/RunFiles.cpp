#include "mapcomm/view/RunFiles.hpp"

#include <filesystem>
#include <stdexcept>

#include "mapcomm/io/Files.hpp"
#include "mapcomm/view/RunReport.hpp"

namespace mapcomm::view {

RgbImage finalRunPicture(const GridShape& grid, const io::RunOutput& output, std::vector<double> estimate) {
  const std::string title = runTitle(output.scenarioName, toString(output.summary.framework), output.summary.seed);
  const int steps = static_cast<int>(output.steps.size());
  RunScene scene;
  if (output.source.loaded) {
    scene = sceneOf(*output.source.loaded, steps, title);
  } else {
    scene.grid = grid;
    scene.totalSteps = steps;
    scene.title = title;
    if (!output.steps.empty()) scene.actorStart = output.steps.front().actorPosition;
  }
  RunMoment moment;
  moment.step = steps;
  moment.estimate = std::move(estimate);
  moment.actorPath.push_back(scene.actorStart);
  for (int cell : output.actorTraversed) moment.actorPath.push_back(grid.cellAt(cell));
  moment.actor = moment.actorPath.back();
  moment.goal = output.steps.empty() ? moment.actor : output.steps.back().goal;
  moment.sensorPath = output.sensorPositions;
  moment.bits = output.summary.bitsTotal;
  moment.messages = output.summary.messages;
  moment.cost = output.summary.accumulatedCost;
  moment.reachedGoal = output.summary.reachedGoal;
  return drawRunPicture(scene, moment);
}

void writeRunOutput(const std::string& folder, const GridShape& grid, io::RunOutput&& output) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw io::MachineFailure(folder + ": cannot create output folder: " + error.message());
  const std::filesystem::path dir(folder);
  io::writeFileAtomically((dir / "steps.csv").string(), io::stepsCsv(output.steps));
  io::writeFileAtomically((dir / "estimate.csv").string(),
                      [&](std::ostream& out) { io::writeEstimateCsv(out, grid, output.finalEstimate); });
  // The estimate moves into the picture: on large maps a copy would be the run's memory peak.
  const std::vector<std::uint8_t> finalPng = encodePng(finalRunPicture(grid, output, std::move(output.finalEstimate)));
  io::writeFileAtomically((dir / "final_map.png").string(), std::string(finalPng.begin(), finalPng.end()));
  io::writeFileAtomically((dir / "report.html").string(), runReportHtml(output, finalPng));
  if (output.source.loaded) io::writeFileAtomically((dir / io::kRunSourceFile).string(), io::runSourceJson(output));
  if (output.source.loaded && !output.source.loaded->scenario.isPair())
    io::writeFileAtomically((dir / "abstractions.csv").string(), io::abstractionsCsv(output.steps, output.source.loaded->scenario));
  io::writeFileAtomically((dir / "summary.json").string(), io::summaryJson(output));  // last: its presence marks a complete run
}

}  // namespace mapcomm::view
