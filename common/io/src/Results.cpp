#include "mapcomm/io/Results.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace mapcomm::io {
namespace {

nlohmann::json percentilesJson(const Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}}; }

std::string stepsCsv(const std::vector<StepRecord>& steps) {
  std::ostringstream out;
  out << std::setprecision(10);
  out << "step,actor_row,actor_col,goal_row,goal_col,sensor_row,sensor_col,theta,k,bits,payload_bytes,packed_bytes,"
         "decoder_ms,encoder_ms,planner_ms,entered_cost,exchange,interval\n";
  for (const StepRecord& s : steps) {
    out << s.step << ',' << s.actorPosition.row << ',' << s.actorPosition.col << ',' << s.goal.row << ',' << s.goal.col << ','
        << s.sensorPosition.row << ',' << s.sensorPosition.col << ',' << s.theta << ',' << s.k << ',' << s.bits << ','
        << s.serializedBytes << ',' << s.payloadBytes << ',' << s.decoderMs << ',' << s.encoderMs << ',' << s.plannerMs << ','
        << s.enteredCost << ',' << (s.informed ? 1 : 0) << ',' << s.interval << '\n';
  }
  return out.str();
}

std::string estimateCsv(const GridShape& grid, const std::vector<double>& values) {
  std::ostringstream out;
  out << std::setprecision(8);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) out << (c ? "," : "") << values[static_cast<std::size_t>(r * grid.cols + c)];
    out << '\n';
  }
  return out.str();
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write");
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": write failed");
  }
  std::filesystem::rename(temporary, path);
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
      {"payload_bytes_total", s.payloadBytesTotal},
      {"packed_bytes_total", s.packedBytesTotal},
      {"messages", s.messages},
      {"exchanges", s.messages},
      {"rejected_samples", s.rejectedSamples},
      {"duplicate_samples", s.duplicateSamples},
      {"foreign_samples", s.foreignSamples},
      {"plan_resends", s.planResends},
      {"sensor_timeouts", s.sensorTimeouts},
      {"decoder_ms", percentilesJson(s.decoderMs)},
      {"encoder_ms", percentilesJson(s.encoderMs)},
      {"planner_ms", percentilesJson(s.plannerMs)},
  };
  return j.dump(2) + "\n";
}

void writeMapPicture(const std::string& path, const GridShape& grid, const std::vector<double>& values,
                     const std::vector<int>& actorCells, const std::vector<Cell>& sensorCells) {
  cv::Mat image(grid.rows, grid.cols, CV_8UC3);
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const auto gray = static_cast<std::uint8_t>(std::lround(255.0 * values[static_cast<std::size_t>(r * grid.cols + c)]));
      image.at<cv::Vec3b>(r, c) = cv::Vec3b(gray, gray, gray);
    }
  for (const Cell& cell : sensorCells)
    if (grid.contains(cell)) image.at<cv::Vec3b>(cell.row, cell.col) = cv::Vec3b(0, 0, 255);  // red (BGR)
  for (int j : actorCells) image.at<cv::Vec3b>(j / grid.cols, j % grid.cols) = cv::Vec3b(255, 0, 0);  // blue
  const int scale = std::max(1, 512 / std::max(grid.rows, grid.cols));
  cv::Mat scaled;
  cv::resize(image, scaled, cv::Size(grid.cols * scale, grid.rows * scale), 0, 0, cv::INTER_NEAREST);
  const std::string temporary = path + ".tmp.png";
  if (!cv::imwrite(temporary, scaled)) throw std::runtime_error(path + ": cannot write picture");
  std::filesystem::rename(temporary, path);
}

void writeRunOutput(const std::string& folder, const GridShape& grid, const RunOutput& output) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::runtime_error(folder + ": cannot create output folder: " + error.message());
  const std::filesystem::path dir(folder);
  writeFileAtomically((dir / "steps.csv").string(), stepsCsv(output.steps));
  writeFileAtomically((dir / "estimate.csv").string(), estimateCsv(grid, output.finalEstimate));
  writeMapPicture((dir / "final_map.png").string(), grid, output.finalEstimate, output.actorTraversed, output.sensorPositions);
  writeFileAtomically((dir / "summary.json").string(), summaryJson(output));  // last: its presence marks a complete run
}

}  // namespace mapcomm::io
