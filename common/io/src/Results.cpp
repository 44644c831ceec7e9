#include "mapcomm/io/Results.hpp"

#include "mapcomm/io/RunPicture.hpp"
#include "mapcomm/io/RunReport.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace mapcomm::io {
namespace {

nlohmann::json percentilesJson(const Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}}; }

nlohmann::json gapsJson(const std::vector<StepRange>& gaps) {
  nlohmann::json list = nlohmann::json::array();
  for (const StepRange& g : gaps) list.push_back({g.first, g.last});
  return list;
}

std::string stepsCsv(const std::vector<StepRecord>& steps) {
  std::ostringstream out;
  out << std::setprecision(10);
  out << "step,actor_row,actor_col,goal_row,goal_col,sensor_row,sensor_col,theta,k,bits,cdr_bytes,packed_bytes,"
         "decoder_ms,encoder_ms,planner_ms,entered_cost,exchange,interval\n";
  for (const StepRecord& s : steps) {
    out << s.step << ',' << s.actorPosition.row << ',' << s.actorPosition.col << ',' << s.goal.row << ',' << s.goal.col << ','
        << s.sensorPosition.row << ',' << s.sensorPosition.col << ',' << s.theta << ',' << s.k << ',' << s.bits << ','
        << s.cdrBytes << ',' << s.packedBytes << ',' << s.decoderMs << ',' << s.encoderMs << ',' << s.plannerMs << ','
        << s.enteredCost << ',' << (s.informed ? 1 : 0) << ',' << s.interval << '\n';
  }
  return out.str();
}

// Streamed to the file: on a 4096 x 4096 map the text is about 170 MB.
void writeEstimateCsv(std::ostream& out, const GridShape& grid, const std::vector<double>& values) {
  out << std::setprecision(8);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) out << (c ? "," : "") << values[static_cast<std::size_t>(r) * grid.cols + c];
    out << '\n';
  }
}

}  // namespace

RgbImage finalRunPicture(const GridShape& grid, const RunOutput& output, std::vector<double> estimate) {
  const std::string title = runTitle(output.scenarioName, output.summary.framework, output.summary.seed);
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

std::string runSourceJson(const RunOutput& output) {
  const std::filesystem::path scenario(output.source.scenarioFile);
  nlohmann::json j = {
      {"format", kRunSourceFormat},
      {"scenario_file", scenario.empty() ? std::string() : std::filesystem::absolute(scenario).lexically_normal().string()},
      {"overrides", output.source.overrides},
      {"framework", output.summary.framework},
      {"seed", output.summary.seed},
      {"steps", output.steps.size()},
  };
  if (output.source.loaded) {
    const Scenario& scenario = output.source.loaded->scenario;
    j["scenario_hash"] = output.source.loaded->hash;
    // For pictures drawn outside C++ (scripts/report's Fig. 4): what the result files lack.
    j["map_file"] = scenario.mapFile;
    j["prior_mean"] = scenario.priorMean;
    j["sensor_window"] = {scenario.sensor.window.rows, scenario.sensor.window.cols};
  }
  return j.dump(2) + "\n";
}

std::string summaryJson(const RunOutput& output) {
  const RunSummary& s = output.summary;
  nlohmann::json j = {
      {"scenario", output.scenarioName},
      {"framework", s.framework},
      {"seed", s.seed},
      {"sensor_seed", output.sensorSeed ? nlohmann::json(*output.sensorSeed) : nlohmann::json(nullptr)},
      {"steps", s.steps},
      {"reached_goal", s.reachedGoal},
      {"accumulated_cost", s.accumulatedCost},
      {"bits_total", s.bitsTotal},
      {"cdr_bytes_total", s.cdrBytesTotal},
      {"packed_bytes_total", s.packedBytesTotal},
      {"messages", s.messages},
      {"exchanges", s.messages},
      {"rejected_samples", s.rejectedSamples},
      {"duplicate_samples", s.duplicateSamples},
      {"foreign_samples", s.foreignSamples},
      {"plan_resends", s.planResends},
      {"sensor_timeouts", s.sensorTimeouts},
      {"sensor_gaps", gapsJson(s.sensorGaps)},
      {"decoder_ms", percentilesJson(s.decoderMs)},
      {"encoder_ms", percentilesJson(s.encoderMs)},
      {"planner_ms", percentilesJson(s.plannerMs)},
  };
  return j.dump(2) + "\n";
}

void writeSensorOutput(const std::string& folder, const SensorOutput& output) {
  std::ostringstream csv;
  csv << std::setprecision(10) << "step,sensor_row,sensor_col,theta,packed_bytes,cdr_bytes,encoder_ms,costs\n";
  std::vector<double> encoder;
  for (const SensorStepRecord& s : output.steps) {
    csv << s.step << ',' << s.position.row << ',' << s.position.col << ',' << s.theta << ',' << s.packedBytes << ','
        << s.cdrBytes << ',' << s.encoderMs << ',';
    for (std::size_t i = 0; i < s.costs.size(); ++i) csv << (i ? ";" : "") << s.costs[i];
    csv << '\n';
    encoder.push_back(s.encoderMs);
  }
  const std::filesystem::path dir(folder);
  writeFileAtomically((dir / "sensor_steps.csv").string(), csv.str());
  const nlohmann::ordered_json j = {
      {"framework", output.framework},
      {"seed", output.seed},
      {"messages_sent", output.steps.size()},
      {"rejected_samples", output.rejectedSamples},
      {"duplicate_samples", output.duplicateSamples},
      {"abstraction_resends", output.abstractionResends},
      {"foreign_samples", output.foreignSamples},
      {"lost_actor", output.lostActor},
      {"encoder_ms", percentilesJson(percentiles(encoder))},
  };
  writeFileAtomically((dir / "sensor_summary.json").string(), j.dump(2) + "\n");
}

void writeRunOutput(const std::string& folder, const GridShape& grid, RunOutput&& output) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw MachineFailure(folder + ": cannot create output folder: " + error.message());
  const std::filesystem::path dir(folder);
  writeFileAtomically((dir / "steps.csv").string(), stepsCsv(output.steps));
  writeFileAtomically((dir / "estimate.csv").string(),
                      [&](std::ostream& out) { writeEstimateCsv(out, grid, output.finalEstimate); });
  // The estimate moves into the picture: on large maps a copy would be the run's memory peak.
  const std::vector<std::uint8_t> finalPng = encodePng(finalRunPicture(grid, output, std::move(output.finalEstimate)));
  writeFileAtomically((dir / "final_map.png").string(), std::string(finalPng.begin(), finalPng.end()));
  writeFileAtomically((dir / "report.html").string(), runReportHtml(output, finalPng));
  if (output.source.loaded) writeFileAtomically((dir / kRunSourceFile).string(), runSourceJson(output));
  writeFileAtomically((dir / "summary.json").string(), summaryJson(output));  // last: its presence marks a complete run
}

}  // namespace mapcomm::io
