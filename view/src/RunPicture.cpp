#include "mapcomm/view/RunPicture.hpp"

#include "mapcomm/io/Files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace mapcomm::view {
namespace {

// Colours, BGR (OpenCV's order), one per layer; the legend lists the same ones.
const cv::Scalar kActorColour(255, 120, 40);     // blue
const cv::Scalar kPlanColour(0, 215, 255);       // yellow
const cv::Scalar kSensorColour(60, 60, 235);     // red
const cv::Scalar kStartColour(80, 200, 40);      // green
const cv::Scalar kGoalColour(0, 140, 255);       // orange
const cv::Scalar kPanelColour(38, 34, 30);
const cv::Scalar kTextColour(235, 235, 235);
const cv::Scalar kDimTextColour(170, 170, 170);
const cv::Vec3d kUnknownTint(110, 80, 60);       // blue-grey, mixed into the faded true map
constexpr double kTruthFade = 0.45;              // share of the true map's grey in unknown cells
constexpr double kFootprintAlpha = 0.22;
constexpr int kPanelWidth = 270;
constexpr int kTimeBarHeight = 30;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point centreOf(const Cell& cell, int s) { return {cell.col * s + s / 2, cell.row * s + s / 2}; }

void drawPath(cv::Mat& image, const std::vector<Cell>& path, int s, const cv::Scalar& colour, int thickness) {
  if (path.size() < 2) return;
  std::vector<cv::Point> points;
  points.reserve(path.size());
  for (const Cell& c : path) points.push_back(centreOf(c, s));
  cv::polylines(image, points, false, colour, thickness, cv::LINE_AA);
}

cv::Rect windowRect(const Cell& centre, const WindowShape& window, int s) {
  return {(centre.col - window.cols / 2) * s, (centre.row - window.rows / 2) * s, window.cols * s, window.rows * s};
}

// The estimate where the Actor has information, the faded true map where it has none.
void drawMapLayer(cv::Mat& map, const RunScene& scene, const RunMoment& moment) {
  const GridShape& g = scene.grid;
  const bool haveTruth = !scene.truth.empty(), haveEstimate = !moment.estimate.empty();
  for (int r = 0; r < g.rows; ++r) {
    auto* row = map.ptr<cv::Vec3b>(r);
    for (int c = 0; c < g.cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c);
      const bool known = haveEstimate && (!haveTruth || std::abs(moment.estimate[i] - scene.priorMean) > 1e-9);
      if (known) {
        const auto grey = cv::saturate_cast<std::uint8_t>(255.0 * moment.estimate[i]);
        row[c] = cv::Vec3b(grey, grey, grey);
      } else if (haveTruth) {
        const double grey = 255.0 * scene.truth[i];
        row[c] = cv::Vec3b(cv::saturate_cast<std::uint8_t>(kTruthFade * grey + (1 - kTruthFade) * kUnknownTint[0]),
                           cv::saturate_cast<std::uint8_t>(kTruthFade * grey + (1 - kTruthFade) * kUnknownTint[1]),
                           cv::saturate_cast<std::uint8_t>(kTruthFade * grey + (1 - kTruthFade) * kUnknownTint[2]));
      } else {
        row[c] = cv::Vec3b(0, 0, 0);
      }
    }
  }
}

// At cell resolution, before scaling: every window the Sensor sent, tinted once.
void drawFootprint(cv::Mat& small, const RunScene& scene, const RunMoment& moment) {
  if (scene.sensorWindow.rows <= 0 || moment.sensorPath.empty()) return;
  const GridShape& g = scene.grid;
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(g.cellCount()), 0);
  const int halfRows = scene.sensorWindow.rows / 2, halfCols = scene.sensorWindow.cols / 2;
  for (const Cell& centre : moment.sensorPath)
    for (int r = std::max(0, centre.row - halfRows); r <= std::min(g.rows - 1, centre.row + halfRows); ++r)
      for (int c = std::max(0, centre.col - halfCols); c <= std::min(g.cols - 1, centre.col + halfCols); ++c)
        covered[static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c)] = 1;
  for (int r = 0; r < g.rows; ++r) {
    auto* row = small.ptr<cv::Vec3b>(r);
    for (int c = 0; c < g.cols; ++c) {
      if (!covered[static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c)]) continue;
      for (int k = 0; k < 3; ++k)
        row[c][k] = cv::saturate_cast<std::uint8_t>((1 - kFootprintAlpha) * row[c][k] + kFootprintAlpha * kSensorColour[k]);
    }
  }
}

void drawScaleBar(cv::Mat& image, const GridShape& grid, int s) {
  // A round number of cells, about a fifth of the map's width.
  const int target = std::max(1, grid.cols / 5);
  int cells = 1;
  for (int candidate : {1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000})
    if (candidate <= target) cells = candidate;
  const int x0 = 12, y0 = image.rows - 14, length = cells * s;
  cv::rectangle(image, cv::Rect(x0 - 6, y0 - 24, length + 12, 34), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::line(image, {x0, y0}, {x0 + length, y0}, kTextColour, 2);
  cv::line(image, {x0, y0 - 5}, {x0, y0 + 4}, kTextColour, 2);
  cv::line(image, {x0 + length, y0 - 5}, {x0 + length, y0 + 4}, kTextColour, 2);
  cv::putText(image, std::to_string(cells) + " cells", {x0, y0 - 9}, kFont, 0.45, kTextColour, 1, cv::LINE_AA);
}

void drawMarkers(cv::Mat& image, const RunScene& scene, const RunMoment& moment, int s) {
  const int radius = std::max(5, 3 * s);
  const cv::Point start = centreOf(scene.actorStart, s);
  cv::rectangle(image, start - cv::Point(radius, radius), start + cv::Point(radius, radius), kStartColour, 2, cv::LINE_AA);
  const cv::Point goal = centreOf(moment.goal, s);
  cv::circle(image, goal, radius + 2, kGoalColour, 2, cv::LINE_AA);
  cv::circle(image, goal, 2, kGoalColour, cv::FILLED, cv::LINE_AA);
  if (!moment.sensorPath.empty()) {
    const Cell& sensor = moment.sensorPath.back();
    if (moment.sensorSentThisStep && scene.sensorWindow.rows > 0)
      cv::rectangle(image, windowRect(sensor, scene.sensorWindow, s), kSensorColour, 2);
    cv::circle(image, centreOf(sensor, s), std::max(3, s + 2), kSensorColour, cv::FILLED, cv::LINE_AA);
  }
  cv::circle(image, centreOf(moment.actor, s), std::max(4, s + 3), cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
  cv::circle(image, centreOf(moment.actor, s), std::max(3, s + 1), kActorColour, cv::FILLED, cv::LINE_AA);
}

int putLine(cv::Mat& panel, const std::string& text, int y, double size = 0.5, const cv::Scalar& colour = kTextColour) {
  cv::putText(panel, text, {14, y}, kFont, size, colour, 1, cv::LINE_AA);
  return y + static_cast<int>(34 * size + 6);
}

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

void drawSidePanel(cv::Mat& panel, const RunScene& scene, const RunMoment& moment) {
  panel.setTo(kPanelColour);
  int y = 26;
  if (!scene.title.empty()) y = putLine(panel, scene.title, y, 0.55);
  y += 4;
  y = putLine(panel, "step      " + std::to_string(moment.step) + (scene.totalSteps > 0 ? " / " + std::to_string(scene.totalSteps) : ""), y);
  y = putLine(panel, "bits      " + std::to_string(moment.bits), y);
  y = putLine(panel, "messages  " + std::to_string(moment.messages), y);
  y = putLine(panel, "cost C    " + fixed(moment.cost, 2), y);
  if (moment.reachedGoal) y = putLine(panel, "goal reached", y, 0.5, kStartColour);
  y += 4;
  y = putLine(panel, "template this step:", y, 0.45, kDimTextColour);
  std::string name = "none";
  if (moment.theta >= 0) {
    name = std::to_string(moment.theta);
    if (moment.theta < static_cast<int>(scene.templateNames.size())) name += " " + scene.templateNames[static_cast<std::size_t>(moment.theta)];
  }
  // Wrap long template names at 30 characters, at most three lines.
  for (int line = 0; line < 3 && !name.empty(); ++line) {
    std::size_t cut = name.size() <= 30 ? name.size() : name.rfind(' ', 30);
    if (cut == std::string::npos || cut == 0) cut = std::min<std::size_t>(30, name.size());
    y = putLine(panel, name.substr(0, cut), y, 0.45);
    name = name.substr(std::min(name.size(), cut + 1));
  }
  y += 10;
  y = putLine(panel, "legend", y, 0.45, kDimTextColour);
  auto swatch = [&](const std::string& label, auto drawSymbol) {
    drawSymbol(cv::Point(26, y - 5));
    cv::putText(panel, label, {46, y}, kFont, 0.45, kTextColour, 1, cv::LINE_AA);
    y += 22;
  };
  swatch("estimate (dark = easy)", [&](cv::Point p) {
    cv::rectangle(panel, cv::Rect(p.x - 9, p.y - 7, 9, 14), cv::Scalar(40, 40, 40), cv::FILLED);
    cv::rectangle(panel, cv::Rect(p.x, p.y - 7, 9, 14), cv::Scalar(200, 200, 200), cv::FILLED);
  });
  swatch("true map, not yet known", [&](cv::Point p) {
    cv::rectangle(panel, cv::Rect(p.x - 9, p.y - 7, 18, 14), cv::Scalar(kUnknownTint[0], kUnknownTint[1], kUnknownTint[2]), cv::FILLED);
  });
  swatch("Actor (rover) and its path", [&](cv::Point p) {
    cv::line(panel, p - cv::Point(10, 0), p + cv::Point(10, 0), kActorColour, 2, cv::LINE_AA);
    cv::circle(panel, p, 5, kActorColour, cv::FILLED, cv::LINE_AA);
  });
  swatch("Actor's current plan", [&](cv::Point p) { cv::line(panel, p - cv::Point(10, 0), p + cv::Point(10, 0), kPlanColour, 2, cv::LINE_AA); });
  swatch("Sensor (drone) and its path", [&](cv::Point p) {
    cv::line(panel, p - cv::Point(10, 0), p + cv::Point(10, 0), kSensorColour, 1, cv::LINE_AA);
    cv::circle(panel, p, 4, kSensorColour, cv::FILLED, cv::LINE_AA);
  });
  swatch("Sensor window / footprint", [&](cv::Point p) {
    cv::rectangle(panel, cv::Rect(p.x - 8, p.y - 7, 16, 14), cv::Scalar(80, 60, 120), cv::FILLED);
    cv::rectangle(panel, cv::Rect(p.x - 8, p.y - 7, 16, 14), kSensorColour, 2);
  });
  swatch("start", [&](cv::Point p) { cv::rectangle(panel, cv::Rect(p.x - 6, p.y - 6, 12, 12), kStartColour, 2, cv::LINE_AA); });
  swatch("goal", [&](cv::Point p) { cv::circle(panel, p, 7, kGoalColour, 2, cv::LINE_AA); });
}

void drawTimeBar(cv::Mat& bar, const RunScene& scene, const RunMoment& moment) {
  bar.setTo(kPanelColour);
  const int x0 = 10, x1 = bar.cols - 120, y0 = 9, y1 = bar.rows - 9;
  cv::rectangle(bar, cv::Rect(x0, y0, x1 - x0, y1 - y0), cv::Scalar(80, 80, 80), cv::FILLED);
  const double fraction = scene.totalSteps > 0 ? std::min(1.0, static_cast<double>(moment.step) / scene.totalSteps) : 0.0;
  cv::rectangle(bar, cv::Rect(x0, y0, static_cast<int>((x1 - x0) * fraction), y1 - y0), kActorColour, cv::FILLED);
  cv::putText(bar, "step " + std::to_string(moment.step) + (scene.totalSteps > 0 ? "/" + std::to_string(scene.totalSteps) : ""),
              {x1 + 8, bar.rows - 10}, kFont, 0.45, kTextColour, 1, cv::LINE_AA);
}

cv::Mat toBgr(const RgbImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

RunScene sceneOf(const io::LoadedScenario& loaded, int totalSteps, const std::string& title) {
  RunScene scene;
  scene.grid = loaded.map.shape();
  scene.truth = loaded.map.values();
  scene.priorMean = loaded.scenario.priorMean;
  scene.actorStart = loaded.scenario.actors.front().start;
  scene.sensorWindow = loaded.scenario.sensors.front().window;
  scene.totalSteps = totalSteps;
  for (const CompressionTemplate& t : loaded.codebook().templates()) scene.templateNames.push_back(t.name);
  scene.title = title;
  return scene;
}

std::string runTitle(const std::string& scenarioName, const std::string& framework, std::uint64_t seed) {
  std::string upper = framework;
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return scenarioName + "  " + upper + "  seed " + std::to_string(seed);
}

void advanceMoment(RunMoment& moment, const StepRecord& record, const Cell& actorNow, std::vector<Cell> plan,
                   double accumulatedCost) {
  if (moment.actorPath.empty()) moment.actorPath.push_back(record.actorPosition);
  if (actorNow != moment.actorPath.back()) moment.actorPath.push_back(actorNow);
  moment.step = record.step + 1;
  moment.actor = actorNow;
  moment.goal = record.goal;
  moment.plan = std::move(plan);
  moment.sensorSentThisStep = record.informed;
  if (record.informed) {
    moment.sensorPath.push_back(record.sensorPosition);
    ++moment.messages;
  }
  moment.theta = record.theta;
  moment.bits += record.bits;
  moment.cost = accumulatedCost;
  moment.reachedGoal = actorNow == record.goal;
}


std::vector<Cell> planFrom(const PlanPacket& plan, const Cell& actorNow) {
  std::vector<Cell> path = plan.path;
  if (path.size() > 1 && path[1] == actorNow) path.erase(path.begin());
  return path;
}

int cellPixels(const GridShape& grid, const PictureOptions& options) {
  const int longest = std::max(1, std::max(grid.rows, grid.cols));
  return std::max(1, (options.minimumMapPixels + longest - 1) / longest);
}

RgbImage drawRunPicture(const RunScene& scene, const RunMoment& moment, const PictureOptions& options) {
  const GridShape& g = scene.grid;
  const auto cells = static_cast<std::size_t>(g.cellCount());
  if (!scene.truth.empty() && scene.truth.size() != cells)
    throw std::invalid_argument("run picture: the true map has " + std::to_string(scene.truth.size()) + " cells, the grid " + std::to_string(cells));
  if (!moment.estimate.empty() && moment.estimate.size() != cells)
    throw std::invalid_argument("run picture: the estimate has " + std::to_string(moment.estimate.size()) + " cells, the grid " + std::to_string(cells));
  const int s = cellPixels(g, options);
  cv::Mat small(g.rows, g.cols, CV_8UC3);
  drawMapLayer(small, scene, moment);
  if (options.footprint) drawFootprint(small, scene, moment);
  cv::Mat map;
  cv::resize(small, map, cv::Size(g.cols * s, g.rows * s), 0, 0, cv::INTER_NEAREST);
  const int pathWidth = std::max(1, s / 2 + 1);
  if (!moment.sensorPath.empty()) {
    drawPath(map, moment.sensorPath, s, kSensorColour, 1);
  }
  drawPath(map, moment.actorPath, s, kActorColour, pathWidth + 1);
  drawPath(map, moment.plan, s, kPlanColour, pathWidth);
  drawMarkers(map, scene, moment, s);
  drawScaleBar(map, g, s);

  const int panelWidth = options.sidePanel ? kPanelWidth : 0;
  const int barHeight = options.timeBar ? kTimeBarHeight : 0;
  const int height = std::max(map.rows, options.sidePanel ? 460 : 0);
  cv::Mat canvas(height + barHeight, map.cols + panelWidth, CV_8UC3, kPanelColour);
  map.copyTo(canvas(cv::Rect(0, 0, map.cols, map.rows)));
  if (options.sidePanel) {
    cv::Mat panel = canvas(cv::Rect(map.cols, 0, panelWidth, height));
    drawSidePanel(panel, scene, moment);
  }
  if (options.timeBar) {
    cv::Mat bar = canvas(cv::Rect(0, height, canvas.cols, barHeight));
    drawTimeBar(bar, scene, moment);
  }
  cv::cvtColor(canvas, canvas, cv::COLOR_BGR2RGB);
  RgbImage out;
  out.width = canvas.cols;
  out.height = canvas.rows;
  out.pixels.assign(canvas.data, canvas.data + canvas.total() * 3);
  return out;
}

std::vector<std::uint8_t> encodePng(const RgbImage& image) {
  std::vector<std::uint8_t> bytes;
  // Compression level 1: a few times faster than the default for a slightly larger file.
  if (!cv::imencode(".png", toBgr(image), bytes, {cv::IMWRITE_PNG_COMPRESSION, 1}))
    throw std::runtime_error("cannot encode a PNG");
  return bytes;
}

void writePng(const std::string& path, const RgbImage& image) {
  const std::vector<std::uint8_t> bytes = encodePng(image);
  io::writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace mapcomm::view
