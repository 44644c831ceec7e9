// The run pictures (live view, replay, final_map.png) and report.html: each layer lands on the
// cells it belongs to, sizes follow the options, and the report embeds what it promises.
#include <gtest/gtest.h>

#include <filesystem>

#include "TinyScenario.hpp"
#include "mapcomm/view/RunPicture.hpp"
#include "mapcomm/view/RunReport.hpp"

namespace mapcomm::view {
namespace {

constexpr int kSide = 100;

RunScene sceneWithWhiteTruth() {
  RunScene scene;
  scene.grid = GridShape{kSide, kSide};
  scene.truth.assign(kSide * kSide, 1.0);
  scene.priorMean = 0.2;
  scene.actorStart = Cell{10, 90};
  scene.sensorWindow = WindowShape{5, 5};
  scene.totalSteps = 40;
  return scene;
}

RunMoment momentWithOneKnownCell() {
  RunMoment moment;
  moment.estimate.assign(kSide * kSide, 0.2);
  moment.estimate[50 * kSide + 50] = 0.6;
  moment.actor = Cell{10, 90};
  moment.goal = Cell{12, 90};
  moment.actorPath = {Cell{10, 90}};
  return moment;
}

const PictureOptions kMapOnly{200, false, false, false};  // 2 pixels per cell

std::array<int, 3> pixel(const RgbImage& image, int x, int y) {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x));
  return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]};
}

TEST(RunPictureTest, KnownCellsShowTheEstimateAndUnknownCellsTheFadedTruth) {
  const RgbImage image = drawRunPicture(sceneWithWhiteTruth(), momentWithOneKnownCell(), kMapOnly);
  ASSERT_EQ(cellPixels(GridShape{kSide, kSide}, kMapOnly), 2);
  EXPECT_EQ(pixel(image, 100, 100), (std::array<int, 3>{153, 153, 153}));  // cell [50, 50]: 0.6 of white
  const std::array<int, 3> unknown = pixel(image, 40, 100);                 // cell [50, 20]: still the prior
  EXPECT_LT(unknown[0], 255) << "the true map is faded, not shown at full strength";
  EXPECT_GT(unknown[2], unknown[0]) << "unknown cells are tinted blue";
}

TEST(RunPictureTest, TheActorIsDrawnWhereItStands) {
  RunMoment moment = momentWithOneKnownCell();
  moment.actor = Cell{50, 70};
  const RgbImage image = drawRunPicture(sceneWithWhiteTruth(), moment, kMapOnly);
  const std::array<int, 3> centre = pixel(image, 70 * 2 + 1, 50 * 2 + 1);
  EXPECT_GT(centre[2], 200);  // blue
  EXPECT_LT(centre[0], 100);
}

TEST(RunPictureTest, TheSensorsFootprintTintsItsWindowsRed) {
  RunMoment moment = momentWithOneKnownCell();
  moment.sensorPath = {Cell{30, 30}};
  PictureOptions withFootprint = kMapOnly;
  withFootprint.footprint = true;
  const RgbImage plain = drawRunPicture(sceneWithWhiteTruth(), moment, kMapOnly);
  const RgbImage tinted = drawRunPicture(sceneWithWhiteTruth(), moment, withFootprint);
  // Cell [28, 28] is inside the 5 x 5 window at [30, 30]; cell [60, 60] is far from it.
  EXPECT_GT(pixel(tinted, 56, 56)[0] - pixel(tinted, 56, 56)[2], pixel(plain, 56, 56)[0] - pixel(plain, 56, 56)[2]);
  EXPECT_EQ(pixel(tinted, 120, 120), pixel(plain, 120, 120));
}

TEST(RunPictureTest, PanelAndTimeBarWidenAndHeightenThePicture) {
  const RgbImage map = drawRunPicture(sceneWithWhiteTruth(), momentWithOneKnownCell(), kMapOnly);
  EXPECT_EQ(map.width, 200);
  EXPECT_EQ(map.height, 200);
  const RgbImage full = drawRunPicture(sceneWithWhiteTruth(), momentWithOneKnownCell(), PictureOptions{200, true, true, true});
  EXPECT_GT(full.width, map.width);
  EXPECT_GT(full.height, map.height);
  EXPECT_EQ(full.pixels.size(), static_cast<std::size_t>(full.width) * full.height * 3);
}

TEST(RunPictureTest, AnEstimateOfTheWrongSizeIsRefused) {
  RunMoment moment = momentWithOneKnownCell();
  moment.estimate.resize(10);
  EXPECT_THROW(drawRunPicture(sceneWithWhiteTruth(), moment, kMapOnly), std::invalid_argument);
}

TEST(RunPictureTest, AdvancingAMomentAccumulatesTheCounters) {
  RunMoment moment;
  StepRecord first;
  first.step = 0;
  first.actorPosition = Cell{1, 1};
  first.goal = Cell{5, 5};
  first.informed = true;
  first.sensorPosition = Cell{3, 3};
  first.theta = 2;
  first.bits = 40;
  advanceMoment(moment, first, Cell{1, 2}, {Cell{1, 2}, Cell{1, 3}}, 0.5);
  StepRecord second = first;
  second.step = 1;
  second.actorPosition = Cell{1, 2};
  second.informed = false;
  second.theta = -1;
  second.bits = 0;
  advanceMoment(moment, second, Cell{1, 3}, {Cell{1, 3}}, 0.9);
  EXPECT_EQ(moment.step, 2);
  EXPECT_EQ(moment.bits, 40);
  EXPECT_EQ(moment.messages, 1);
  EXPECT_DOUBLE_EQ(moment.cost, 0.9);
  EXPECT_EQ(moment.theta, -1);
  EXPECT_FALSE(moment.sensorSentThisStep);
  ASSERT_EQ(moment.actorPath.size(), 3u);
  EXPECT_EQ(moment.actorPath.back(), (Cell{1, 3}));
  ASSERT_EQ(moment.sensorPath.size(), 1u);
}

TEST(RunPictureTest, PlanFromDropsTheCellTheActorLeft) {
  PlanPacket plan;
  plan.path = {Cell{0, 0}, Cell{0, 1}, Cell{0, 2}};
  EXPECT_EQ(planFrom(plan, Cell{0, 1}).size(), 2u);
  EXPECT_EQ(planFrom(plan, Cell{0, 0}).size(), 3u);  // no move: the plan stands
}

TEST(RunReportTest, Base64MatchesTheRfcExamples) {
  EXPECT_EQ(base64({}), "");
  EXPECT_EQ(base64({'f'}), "Zg==");
  EXPECT_EQ(base64({'f', 'o'}), "Zm8=");
  EXPECT_EQ(base64({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
}

TEST(RunReportTest, TheReportEmbedsTheMapAndShowsEveryTemplateUsed) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("mapcomm-report-" + std::to_string(::getpid()));
  const io::LoadedScenario loaded = io::loadScenario(testing::writeTinyScenario(folder));
  std::filesystem::remove_all(folder);
  io::RunOutput output;
  output.scenarioName = "tiny";
  output.source.loaded = &loaded;
  for (int i = 0; i < 3; ++i) {
    StepRecord step;
    step.step = i;
    step.theta = i == 2 ? -1 : 1;
    step.bits = i == 2 ? 0 : 28;
    output.steps.push_back(step);
  }
  output.summary = summarise(output.steps, Framework::AbstractionSelection, 7, true, 1.5);
  const std::string html = runReportHtml(output, {0x89, 'P', 'N', 'G'});
  EXPECT_NE(html.find("src='data:image/png;base64,iVBORw=='"), std::string::npos);
  EXPECT_NE(html.find("Template histogram"), std::string::npos);
  EXPECT_NE(html.find(loaded.codebook().at(1).name), std::string::npos);
  EXPECT_NE(html.find("step 1: 28"), std::string::npos) << "the bits chart has one bar per step";
  EXPECT_EQ(html.find("src='http"), std::string::npos) << "self-contained: nothing fetched";
  EXPECT_NE(html.find("No wire: the run had no DDS link."), std::string::npos) << "in-process: no wire counts";
}

TEST(RunReportTest, SummaryJsonHasWireKeysOnlyWhenCounted) {
  io::RunOutput output;
  output.scenarioName = "tiny";
  output.summary = summarise({}, Framework::AbstractionSelection, 7, true, 1.5);
  const std::string none = io::summaryJson(output);
  EXPECT_EQ(none.find("wire_"), std::string::npos) << "no wire: no key (not zeros)";
  EXPECT_FALSE(io::wireCountsOfSummary(none).has_value());
  output.wire = WireCounts{{3, 400}, {2, 150}};
  const std::string counted = io::summaryJson(output);
  for (const char* key : {"\"wire_datagrams_sent\": 5", "\"wire_bytes_sent\": 550", "\"wire_datagrams_sent_discovery\": 3",
                          "\"wire_bytes_sent_discovery\": 400", "\"wire_datagrams_sent_data\": 2", "\"wire_bytes_sent_data\": 150"})
    EXPECT_NE(counted.find(key), std::string::npos) << key;
  const std::optional<WireCounts> back = io::wireCountsOfSummary(counted);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->discovery.bytes, 400u);
  EXPECT_EQ(back->data.datagrams, 2u);
}

TEST(RunReportTest, TheWireSectionIsRedrawnWithBothProgramsAndTheMergedTimings) {
  io::RunOutput output;
  output.scenarioName = "tiny";
  output.summary = summarise({}, Framework::AbstractionSelection, 7, true, 1.5);
  output.summary.bitsTotal = 80;
  output.sensorProgram = true;
  output.wire = WireCounts{{3, 400}, {2, 150}};
  std::string html = runReportHtml(output, {});
  EXPECT_NE(html.find("<tr><th>Actor</th><td>5</td><td>550</td><td>400</td><td>150</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("in sensor_summary.json (mapcomm-run merges it)"), std::string::npos);
  EXPECT_NE(html.find("until mapcomm-run merges them"), std::string::npos) << "no encoder timing before the merge";
  const std::string before = html;
  ReportWire wire;
  wire.bitsTotal = 80;
  wire.actor = output.wire;
  wire.sensor = WireCounts{{4, 500}, {2, 170}};
  wire.sensorProgram = true;
  wire.encoderMs = Percentiles{1.25, 2.5};
  ASSERT_TRUE(replaceWireSection(html, wire));
  EXPECT_NE(html.find("<tr><th>Sensor</th><td>6</td><td>670</td><td>500</td><td>170</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>both</th><td>11</td><td>1220</td><td>900</td><td>320</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<td colspan='4'>122.00</td>"), std::string::npos) << "8 x 1220 bytes / 80 bits";
  EXPECT_NE(html.find("encoder ms p50 / p99: 1.250 / 2.500"), std::string::npos);
  EXPECT_EQ(html.find("until mapcomm-run merges"), std::string::npos);
  // Only the section changed, and redrawing it again gives the same page.
  EXPECT_EQ(html.substr(0, html.find("<!-- wire -->")), before.substr(0, before.find("<!-- wire -->")));
  EXPECT_EQ(html.substr(html.find("<!-- /wire -->")), before.substr(before.find("<!-- /wire -->")));
  const std::string once = html;
  ASSERT_TRUE(replaceWireSection(html, wire));
  EXPECT_EQ(html, once);
  std::string noSection = "<html></html>";
  EXPECT_FALSE(replaceWireSection(noSection, wire));
  EXPECT_EQ(noSection, "<html></html>");
}

}  // namespace
}  // namespace mapcomm::view
