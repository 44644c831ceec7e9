#include "mapcomm/core/Scenario.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace mapcomm {
namespace {

Cell stepOf(const std::string& direction, const std::string& key, const std::string& source) {
  if (direction == "east") return Cell{0, 1};
  if (direction == "west") return Cell{0, -1};
  if (direction == "south") return Cell{1, 0};
  if (direction == "north") return Cell{-1, 0};
  throw std::invalid_argument(source + ": " + key + " must be one of east, west, south, north, got '" + direction + "'");
}

[[noreturn]] void reject(const Scenario& s, const std::string& key, const std::string& what) {
  throw std::invalid_argument(s.sourceFile + ": " + key + " " + what);
}

void requireOnMap(const Scenario& s, const GridShape& grid, const Cell& cell, const std::string& key) {
  if (!grid.contains(cell))
    reject(s, key, toString(cell) + " is off the map (rows 0.." + std::to_string(grid.rows - 1) + ", cols 0.." +
                       std::to_string(grid.cols - 1) + ")");
}

void requireWindow(const Scenario& s, const GridShape& grid, const WindowShape& w, const std::string& key) {
  if (w.rows <= 0 || w.cols <= 0 || w.rows % 2 == 0 || w.cols % 2 == 0)
    reject(s, key, "must be two odd positive sizes, got [" + std::to_string(w.rows) + ", " + std::to_string(w.cols) + "]");
  if (w.rows > grid.rows || w.cols > grid.cols)
    reject(s, key, "[" + std::to_string(w.rows) + ", " + std::to_string(w.cols) + "] is larger than the map (" +
                       std::to_string(grid.rows) + " x " + std::to_string(grid.cols) + ")");
}

void requirePositive(const Scenario& s, double value, const std::string& key) {
  if (!(value > 0.0)) reject(s, key, "must be positive, got " + formatNumber(value));
}

}  // namespace

Framework parseFramework(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == "u") return Framework::Uninformed;
  if (lower == "as") return Framework::AbstractionSelection;
  if (lower == "fi") return Framework::FullInformation;
  if (lower == "asw") return Framework::WireAware;
  throw std::invalid_argument("--framework must be one of u, as, fi, asw, got '" + text + "'");
}

DecoderKind parseDecoderKind(const std::string& text) {
  if (text == "kalman") return DecoderKind::Kalman;
  if (text == "kalman-sparse") return DecoderKind::KalmanSparse;
  if (text == "qp") return DecoderKind::Qp;
  throw std::invalid_argument("must be 'kalman', 'kalman-sparse' or 'qp', got '" + text + "'");
}

std::string toString(DecoderKind decoder) {
  switch (decoder) {
    case DecoderKind::Kalman: return "kalman";
    case DecoderKind::KalmanSparse: return "kalman-sparse";
    case DecoderKind::Qp: return "qp";
  }
  return "kalman";
}

std::string toString(Framework framework) {
  switch (framework) {
    case Framework::Uninformed: return "u";
    case Framework::AbstractionSelection: return "as";
    case Framework::FullInformation: return "fi";
    case Framework::WireAware: return "asw";
  }
  return "?";
}

std::vector<Cell> lawnmowerPositions(const Cell& start, const LawnmowerPath& path, int count) {
  const Cell lane = stepOf(path.laneDirection, "sensor.path.lane_direction", "lawnmower");
  const Cell shift = stepOf(path.shiftDirection, "sensor.path.shift_direction", "lawnmower");
  std::vector<Cell> positions;
  positions.reserve(static_cast<std::size_t>(std::max(count, 0)));
  Cell at = start;
  int sign = 1;
  int alongLane = 0;  // cells moved along the current lane
  int alongShift = -1;  // -1: on a lane; otherwise cells moved along the shift
  for (int t = 0; t < count; ++t) {
    positions.push_back(at);
    if (alongShift < 0) {
      if (alongLane + 1 < path.laneLength) {
        at = Cell{at.row + sign * lane.row, at.col + sign * lane.col};
        ++alongLane;
        continue;
      }
      alongShift = 0;
    }
    at = Cell{at.row + shift.row, at.col + shift.col};
    if (++alongShift == path.laneSpacing) {
      alongShift = -1;
      alongLane = 0;
      sign = -sign;
    }
  }
  return positions;
}

void validateScenario(const Scenario& s, const GridMap& map, const Codebook& codebook) {
  const GridShape& grid = map.shape();
  requireOnMap(s, grid, s.actor.start, "actor.start");
  requireOnMap(s, grid, s.actor.goal, "actor.goal");
  requireOnMap(s, grid, s.sensor.start, "sensor.start");
  requireWindow(s, grid, s.actor.window, "actor.window");
  requireWindow(s, grid, s.sensor.window, "sensor.window");
  if (s.sensor.window.rows != codebook.window().rows || s.sensor.window.cols != codebook.window().cols)
    reject(s, "sensor.window", "must equal the codebook's window " + std::to_string(codebook.window().rows) + " x " +
                                   std::to_string(codebook.window().cols) + " (" + s.templatesFile + ")");
  requirePositive(s, s.actor.noiseVariance, "actor.noise_variance");
  requirePositive(s, s.channel.noiseVariance, "channel.noise_variance");
  requirePositive(s, s.channel.timeoutSeconds, "channel.timeout");
  requirePositive(s, s.channel.resendSeconds, "channel.resend");
  if (s.channel.resendSeconds > s.channel.timeoutSeconds)
    reject(s, "channel.resend", "must not exceed channel.timeout (" + formatNumber(s.channel.timeoutSeconds) + " s)");
  requirePositive(s, s.encoder.sigma, "encoder.sigma");
  if (!(s.encoder.lambdaPerCell >= 0.0)) reject(s, "encoder.lambda_per_cell", "must be >= 0");
  if (s.encoder.maxInterval < 1 || s.encoder.maxInterval > 1000)
    reject(s, "encoder.max_interval", "must be in 1..1000, got " + std::to_string(s.encoder.maxInterval));
  if (!(s.encoder.messageBits >= 0.0 && s.encoder.messageBits <= 1e9))
    reject(s, "encoder.message_bits", "must be in 0..1e9 bits");
  if (s.actor.maxSteps < 0) reject(s, "actor.max_steps", "must be >= 0 (0: 4 * (rows + cols))");
  if (s.sensor.horizon < 0) reject(s, "sensor.horizon", "must be >= 0");
  if (!(s.priorMean >= 0.0 && s.priorMean <= 1.0)) reject(s, "prior.mean", "must be in [0, 1]");
  if (!(s.planner.epsilon > s.priorMean && s.planner.epsilon <= 1.0))
    reject(s, "planner.epsilon", "must satisfy prior.mean < epsilon <= 1 (prior.mean = " + formatNumber(s.priorMean) +
                                     "), got " + formatNumber(s.planner.epsilon));
  if (!(s.planner.a >= 0.0)) reject(s, "planner.a", "must be >= 0");
  if (s.bits.value < 1 || s.bits.value > 16) reject(s, "bits.value", "must be in [1, 16]");
  // Errors name the scenario file: bits.index is its key (found by tests/fuzz/scenario_yaml).
  if (s.bits.index < 0 || s.bits.index > 16) reject(s, "bits.index", "must be in [0, 16], got " + std::to_string(s.bits.index));
  codebook.checkIndexBits(s.bits.index, s.sourceFile + " (bits.index, codebook " + s.templatesFile + ")");
  if (codebook.fullResolutionIndex() < 0)
    reject(s, "templates", "codebook " + s.templatesFile + " needs a full-resolution template (all '#') for FI");
  if (map.at(s.actor.start) > s.planner.epsilon)
    reject(s, "actor.start", toString(s.actor.start) + " is impassable (x = " + formatNumber(map.at(s.actor.start)) +
                                 " > planner.epsilon)");
  if (map.at(s.actor.goal) > s.planner.epsilon)
    reject(s, "actor.goal", toString(s.actor.goal) + " is impassable (x = " + formatNumber(map.at(s.actor.goal)) +
                                " > planner.epsilon)");
  const LawnmowerPath& p = s.sensor.path;
  if (p.laneLength < 1) reject(s, "sensor.path.lane_length", "must be >= 1");
  if (p.laneSpacing < 1) reject(s, "sensor.path.lane_spacing", "must be >= 1");
  const Cell lane = stepOf(p.laneDirection, "sensor.path.lane_direction", s.sourceFile);
  const Cell shift = stepOf(p.shiftDirection, "sensor.path.shift_direction", s.sourceFile);
  if (lane.row * shift.row + lane.col * shift.col != 0)
    reject(s, "sensor.path.shift_direction", "must be perpendicular to sensor.path.lane_direction");
  // The lawnmower path never visits a cell twice (between lanes it only moves on along
  // shift_direction), so a horizon beyond rows * cols leaves the map. Checked first because the
  // positions below are computed for the whole horizon (sensor.horizon=2^31-1 asked for 16 GB).
  const long long cells = static_cast<long long>(grid.rows) * grid.cols;
  if (s.sensor.horizon > cells)
    reject(s, "sensor.horizon", "must be <= rows * cols = " + std::to_string(cells) +
                                    " (a longer lawnmower path leaves the map)");
  const std::vector<Cell> positions = lawnmowerPositions(s.sensor.start, p, s.sensor.horizon);
  for (std::size_t t = 0; t < positions.size(); ++t) {
    if (!grid.contains(positions[t]))
      reject(s, "sensor.path", "leaves the map at step " + std::to_string(t) + " (" + toString(positions[t]) +
                                   "); shorten sensor.horizon or change the pattern");
  }
}

}  // namespace mapcomm
