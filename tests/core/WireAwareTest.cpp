// ASW (docs/asw.md): the interval choice follows the objective, reduces to AS's choice when the
// wire is free and one step apart, and its wire formats round-trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "TinyScenario.hpp"
#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/core/PayloadCoding.hpp"
#include "mapcomm/core/PlanCoding.hpp"
#include "mapcomm/core/WireAwareEncoder.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm {
namespace {

EncoderChoice asChoice(std::vector<double> residuals, std::vector<int> cells, double unsent, double lambda) {
  EncoderChoice c;
  c.sentCells = cells;
  c.unsentCost = unsent;
  for (std::size_t i = 0; i < residuals.size(); ++i) c.costs.push_back(residuals[i] + lambda * cells[i]);
  return c;
}

// Brute force over theta and k of the documented objective.
WireAwareChoice bruteForce(const EncoderChoice& as, const EncoderParams& e, const BitParams& b, int kMax) {
  double bestResidual = 1e300;
  for (std::size_t t = 0; t < as.costs.size(); ++t) bestResidual = std::min(bestResidual, as.costs[t] - e.lambdaPerCell * as.sentCells[t]);
  const double delta = std::max(0.0, as.unsentCost - bestResidual);
  WireAwareChoice best{-1, 1, 1e300};
  for (std::size_t t = 0; t < as.costs.size(); ++t)
    for (int k = 1; k <= kMax; ++k) {
      const double residual = as.costs[t] - e.lambdaPerCell * as.sentCells[t];
      const double c = residual + e.lambdaPerCell / b.value * (b.index + as.sentCells[t] * b.value + gammaBits(k)) +
                       delta * (k - 1) / 2.0 + e.lambdaPerCell / b.value * e.messageBits / k;
      if (c < best.cost - 1e-15) best = WireAwareChoice{static_cast<int>(t), k, c};
    }
  return best;
}

TEST(WireAwareEncoderTest, MatchesTheObjectiveByBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  EncoderParams e;
  BitParams b;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> residuals;
    std::vector<int> cells;
    for (int t = 0; t < 6; ++t) {
      residuals.push_back(u(rng) * 2);
      cells.push_back(1 + static_cast<int>(rng() % 200));
    }
    e.messageBits = u(rng) * 4000;
    e.lambdaPerCell = u(rng) * 0.05;
    const EncoderChoice as = asChoice(residuals, cells, 2.5 * u(rng) + 1.0, e.lambdaPerCell);
    const WireAwareChoice got = selectWireAware(as, e, b, 10);
    const WireAwareChoice want = bruteForce(as, e, b, 10);
    EXPECT_EQ(got.theta, want.theta);
    EXPECT_EQ(got.interval, want.interval);
    EXPECT_NEAR(got.cost, want.cost, 1e-12);
  }
}

TEST(WireAwareEncoderTest, ExchangesThinOutWhereTheyDoNotMatterAndNotWhereTheyDo) {
  EncoderParams e;
  BitParams b;
  // Nothing to gain now (the window is off the path): wait as long as allowed.
  EncoderChoice idle = asChoice({0.1, 0.1}, {1, 225}, 0.1, e.lambdaPerCell);
  EXPECT_EQ(selectWireAware(idle, e, b, 8).interval, 8);
  // A large gain now: exchange again at the next step.
  EncoderChoice busy = asChoice({0.5, 0.1}, {1, 225}, 500.0, e.lambdaPerCell);
  EXPECT_EQ(selectWireAware(busy, e, b, 8).interval, 1);
  EXPECT_EQ(selectWireAware(busy, e, b, 1).interval, 1);
}

TEST(WireAwareEncoderTest, FreeWireIsAsChoiceEveryStep) {
  std::mt19937 rng(5);
  EncoderParams e;
  e.messageBits = 0;
  BitParams b;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> residuals;
    std::vector<int> cells;
    for (int t = 0; t < 8; ++t) {
      residuals.push_back(std::uniform_real_distribution<double>(0, 1)(rng));
      cells.push_back(1 + static_cast<int>(rng() % 100));
    }
    // Delta from large down to exactly 0 (nothing to gain now): still AS, every step.
    const double best = *std::min_element(residuals.begin(), residuals.end());
    const EncoderChoice as = asChoice(residuals, cells, trial % 2 ? best : 2.0, e.lambdaPerCell);
    int asTheta = 0;
    for (std::size_t t = 1; t < as.costs.size(); ++t)
      if (as.costs[t] < as.costs[static_cast<std::size_t>(asTheta)]) asTheta = static_cast<int>(t);
    const WireAwareChoice wire = selectWireAware(as, e, b, 8);
    EXPECT_EQ(wire.theta, asTheta);
    EXPECT_EQ(wire.interval, 1);
  }
}

TEST(WireAwareFormatsTest, PayloadCarriesTheIntervalAndPlansTheTrail) {
  const GridShape grid{20, 20};
  const std::string filled = [] {
    std::string g;
    for (int r = 0; r < 3; ++r) g += "abc\n";
    return g;
  }();
  const Codebook codebook = Codebook::parse("window 3 3\ntemplate cols\n" + filled, "one");
  BitParams bits;
  bits.index = 1;
  for (int interval : {1, 2, 7, 300}) {
    AbstractionPacket packet{5, encodePayload(0, {1, 2, 4095}, Framework::WireAware, bits, interval)};
    DecodedAbstraction out;
    ASSERT_FALSE(decodeAbstraction(packet, Cell{5, 5}, grid, codebook, Framework::WireAware, bits, out).has_value());
    EXPECT_EQ(out.interval, interval);
    EXPECT_EQ(out.codes, (std::vector<std::uint32_t>{1, 2, 4095}));
    EXPECT_EQ(out.bits, gammaBits(static_cast<std::uint32_t>(interval)) + 1 + 3 * 12);
  }
  // The trail, with a step where the Actor stayed, round-trips; a plan without trail bits is refused.
  PlanPacket plan;
  plan.step = 9;
  plan.actorPosition = Cell{4, 6};
  plan.path = {Cell{4, 6}, Cell{4, 7}};
  plan.trail = {Cell{3, 4}, Cell{3, 5}, Cell{3, 5}, Cell{4, 5}};
  const PlanFrame frame{9, encodePlanBody(plan, nullptr, grid, true)};
  PlanPacket back;
  const auto none = [](std::uint32_t) -> const std::vector<Cell>* { return nullptr; };
  ASSERT_FALSE(decodePlanBody(frame, grid, none, back, true).has_value());
  EXPECT_EQ(back.trail, plan.trail);
  EXPECT_EQ(back.path, plan.path);
  const PlanFrame noTrail{9, encodePlanBody(PlanPacket{9, Cell{4, 6}, plan.path, {}, false, {}, {}}, nullptr, grid, false)};
  EXPECT_TRUE(decodePlanBody(noTrail, grid, none, back, true).has_value());
}

TEST(WireAwareRunTest, ExchangesFewerTimesThanAsAndReachesTheGoal) {
  const auto folder = std::filesystem::temp_directory_path() / ("mapcomm-asw-" + std::to_string(::getpid()));
  const io::LoadedScenario loaded = io::loadScenario(testing::writeTinyScenario(folder));
  std::filesystem::remove_all(folder);
  const InProcessResult as = runInProcess(loaded.scenario, loaded.map, loaded.codebook(), Framework::AbstractionSelection, 2);
  const InProcessResult asw = runInProcess(loaded.scenario, loaded.map, loaded.codebook(), Framework::WireAware, 2);
  EXPECT_TRUE(asw.summary.reachedGoal);
  EXPECT_LT(asw.summary.messages, as.summary.messages);
  // Each exchange names the next one: the informed steps are exactly those announced.
  int next = 0;
  for (const StepRecord& s : asw.steps) {
    if (s.step >= loaded.scenario.sensors.front().horizon) break;
    EXPECT_EQ(s.informed, s.step == next) << "step " << s.step;
    if (s.informed) next = s.step + s.interval;
  }
}

TEST(WireAwareScenarioTest, BadKeysNameTheRange) {
  const auto folder = std::filesystem::temp_directory_path() / ("mapcomm-aswkeys-" + std::to_string(::getpid()));
  const std::string file = testing::writeTinyScenario(folder);
  for (const std::string& bad : {std::string("encoder.max_interval=0"), std::string("encoder.message_bits=-1")}) {
    try {
      io::loadScenario(file, {bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find('='))), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace mapcomm
