#pragma once
// Pictures of a run: the layers that the live view (app/LiveView), the replay (mapcomm-replay),
// final_map.png and report.html share, drawn in one place.
//
// Layers, bottom to top: the estimate in grey (dark = easy), with the true map faded and tinted
// blue where the estimate is still the prior (the Actor knows nothing there yet); the Sensor's
// footprint (every window it sent, tinted red); the Sensor's path (red) and current window
// (red frame); the Actor's path (blue) and current plan (yellow); start (green square) and goal
// (orange ring) markers; a scale bar in cells. Optional: a side panel with the counters and a
// legend, and a time bar along the bottom.
//
// Pixel geometry: cell [r, c] covers pixels [r * s, (r + 1) * s) x [c * s, (c + 1) * s), with
// s = cellPixels(grid, ...), so the map keeps its orientation (row 0 at the top).
#include <cstdint>
#include <string>
#include <vector>

#include "mapcomm/core/Messages.hpp"
#include "mapcomm/core/StepRecord.hpp"
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm::view {

/// What does not change during a run.
struct RunScene {
  GridShape grid;
  std::vector<double> truth;      // the true map, row-major, values in [0, 1]; empty: no underlay
  double priorMean = 0.2;         // estimate cells equal to it (never informed) show the truth
  Cell actorStart;
  WindowShape sensorWindow{0, 0};  // the Sensor's window; {0, 0}: no footprint or frame
  int totalSteps = 0;             // the time bar's full length (the run's step limit or length)
  std::vector<std::string> templateNames;  // by theta; for the counters
  std::string title;              // e.g. "mars  AS  seed 1"
};

/// One moment of a run: the state after a step.
struct RunMoment {
  int step = 0;                    // steps completed
  std::vector<double> estimate;    // projected estimate, row-major; empty: draw the truth only
  Cell actor;                      // p^A now
  Cell goal;
  std::vector<Cell> actorPath;     // every position so far, from the start
  std::vector<Cell> plan;          // the current plan (from p^A to the goal), may be empty
  std::vector<Cell> sensorPath;    // p^S of every abstraction applied so far
  bool sensorSentThisStep = false; // draw the Sensor's window at the last sensorPath entry
  int theta = -1;                  // template applied at this step (-1: none)
  long long bits = 0;              // bits received so far
  int messages = 0;                // abstractions applied so far
  double cost = 0.0;               // accumulated cost C so far
  bool reachedGoal = false;
};

struct PictureOptions {
  int minimumMapPixels = 512;  // the map is scaled by a whole factor to at least this (longest side)
  bool sidePanel = true;       // counters and legend at the right
  bool timeBar = false;        // progress step / totalSteps along the bottom
  bool footprint = true;       // tint every window the Sensor sent
};

/// An 8-bit RGB image, row-major, 3 bytes per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

/// The scene of a run of `loaded`: true map, prior, start, Sensor window, template names.
/// `title` is e.g. "mars  AS  seed 1"; `totalSteps` the time bar's length.
RunScene sceneOf(const io::LoadedScenario& loaded, int totalSteps, const std::string& title);

/// "<scenario>  <FRAMEWORK>  seed <seed>", the pictures' title.
std::string runTitle(const std::string& scenarioName, const std::string& framework, std::uint64_t seed);

/// Advances `moment` by one finished step: the Actor's new position `actorNow` (after its move),
/// the plan it holds, and the step's record (counters, template, the Sensor's position).
void advanceMoment(RunMoment& moment, const StepRecord& record, const Cell& actorNow, std::vector<Cell> plan,
                   double accumulatedCost);

/// The plan the Actor sent at the start of a step (from the position before its move), started
/// where the Actor stands now.
std::vector<Cell> planFrom(const PlanPacket& plan, const Cell& actorNow);

/// Pixels per cell for a grid under `options`.
int cellPixels(const GridShape& grid, const PictureOptions& options);

/// Draws one moment. Throws std::invalid_argument if the estimate or truth size does not match.
RgbImage drawRunPicture(const RunScene& scene, const RunMoment& moment, const PictureOptions& options = {});

/// PNG bytes of an image.
std::vector<std::uint8_t> encodePng(const RgbImage& image);

/// Writes a PNG atomically (temporary file, then rename); throws naming the file on failure.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace mapcomm::view
