// The frameworks' step loop on a small scenario: it reaches the goal, is reproducible, and the
// Sensor's messages obey the bit arithmetic.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "TinyScenario.hpp"
#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/ActorLoop.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/core/InProcessSensorChannel.hpp"
#include "mapcomm/core/SensorAgent.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm {
namespace {

class InProcessRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("mapcomm-inprocess-" + std::to_string(::getpid()));
    loaded_ = std::make_unique<io::LoadedScenario>(io::loadScenario(testing::writeTinyScenario(folder_)));
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  InProcessResult run(Framework f, std::uint64_t seed) {
    return runInProcess(loaded_->scenario, loaded_->map, loaded_->codebook(), f, seed);
  }
  std::filesystem::path folder_;
  std::unique_ptr<io::LoadedScenario> loaded_;
};

TEST_F(InProcessRunTest, EveryFrameworkReachesTheGoal) {
  for (Framework f : {Framework::Uninformed, Framework::AbstractionSelection, Framework::FullInformation}) {
    const InProcessResult r = run(f, 7);
    EXPECT_TRUE(r.summary.reachedGoal) << toString(f);
    EXPECT_GT(r.summary.accumulatedCost, 0.0);
    EXPECT_EQ(r.actorTraversed.size(), static_cast<std::size_t>(r.summary.steps));
  }
}

TEST_F(InProcessRunTest, SameSeedSameRunDifferentSeedDifferentNoise) {
  const InProcessResult a = run(Framework::AbstractionSelection, 11);
  const InProcessResult b = run(Framework::AbstractionSelection, 11);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].theta, b.steps[i].theta);
    EXPECT_EQ(a.steps[i].actorPosition, b.steps[i].actorPosition);
  }
  EXPECT_EQ(a.finalEstimate, b.finalEstimate);
  const InProcessResult c = run(Framework::AbstractionSelection, 12);
  EXPECT_NE(a.finalEstimate, c.finalEstimate);
}

TEST_F(InProcessRunTest, BitsFollowTheTemplatesAndAsSendsFarLessThanFi) {
  const InProcessResult as = run(Framework::AbstractionSelection, 3);
  const InProcessResult fi = run(Framework::FullInformation, 3);
  const Scenario& s = loaded_->scenario;
  const int messages = std::min(s.sensors.front().horizon, fi.summary.steps);
  EXPECT_EQ(fi.summary.messages, messages);
  long long fiBits = 0;
  for (const StepRecord& step : fi.steps) {
    if (!step.informed) continue;
    EXPECT_EQ(step.theta, loaded_->codebook().fullResolutionIndex());
    EXPECT_EQ(step.bits, static_cast<long long>(step.k) * s.bits.value);  // no index bits in FI
    EXPECT_EQ(step.packedBytes, bytesForBits(step.bits));
    fiBits += step.bits;
  }
  EXPECT_EQ(fi.summary.bitsTotal, fiBits);
  for (const StepRecord& step : as.steps) {
    if (!step.informed) continue;
    EXPECT_EQ(step.bits, static_cast<long long>(step.k) * s.bits.value + s.bits.index);
    EXPECT_EQ(step.packedBytes, bytesForBits(step.bits));
  }
  EXPECT_GT(as.summary.messages, 0) << "AS sent nothing: fewer bits than FI would prove nothing";
  EXPECT_LT(as.summary.bitsTotal, fi.summary.bitsTotal / 4);
}

TEST_F(InProcessRunTest, SensorInformationLowersTheCost) {
  // The wall and the block are unknown to the uninformed rover; the Sensor sees them.
  const double u = run(Framework::Uninformed, 5).summary.accumulatedCost;
  const double fi = run(Framework::FullInformation, 5).summary.accumulatedCost;
  const double as = run(Framework::AbstractionSelection, 5).summary.accumulatedCost;
  EXPECT_LT(fi, u);
  EXPECT_LT(as, u);
}

TEST(AbstractionPacketTest, MalformedPacketsAreRejectedWithoutChangingTheEstimate) {
  const auto folder = std::filesystem::temp_directory_path() / ("mapcomm-packets-" + std::to_string(::getpid()));
  const io::LoadedScenario loaded = io::loadScenario(testing::writeTinyScenario(folder));
  std::filesystem::remove_all(folder);
  ActorAgent actor(loaded.scenario, loaded.map, {&loaded.codebook()}, Framework::AbstractionSelection, 1);
  SensorAgent sensor(loaded.scenario, loaded.map, {&loaded.codebook()}, Framework::AbstractionSelection, 1);
  const PlanPacket plan = actor.beginStep();
  const AbstractionPacket good = sensor.respond(plan);
  const std::vector<double> before = actor.decoder().projectedMean();

  AbstractionPacket shortPayload = good;
  shortPayload.payload.pop_back();
  AbstractionPacket longPayload = good;
  longPayload.payload.push_back(0);
  AbstractionPacket wrongStep = good;
  wrongStep.step = 5;
  for (const AbstractionPacket* p : {&shortPayload, &longPayload, &wrongStep}) {
    EXPECT_TRUE(actor.applyAbstraction(*p).has_value());
    EXPECT_EQ(actor.decoder().projectedMean(), before);
  }
  EXPECT_FALSE(actor.applyAbstraction(good).has_value());
  const auto duplicate = actor.applyAbstraction(good);
  ASSERT_TRUE(duplicate.has_value());
  EXPECT_NE(duplicate->reason.find("duplicate"), std::string::npos);

  // Template index out of range: a 2-template codebook where 4 index bits could say 0..15.
  auto filled = [](char label) {
    std::string grid;
    for (int r = 0; r < 15; ++r) grid += std::string(15, label) + "\n";
    return grid;
  };
  const Codebook small = Codebook::parse("window 15 15\ntemplate a\n" + filled('#') + "template b\n" + filled('a'), "two");
  DecodedAbstraction decoded;
  AbstractionPacket outOfRange = good;
  outOfRange.payload.assign(bytesForBits(4 + 12), 0);
  outOfRange.payload[0] = 0x50;  // theta = 5
  const auto rejection = decodeAbstraction(outOfRange, loaded.scenario.sensors.front().start, loaded.map.shape(), small,
                                           Framework::AbstractionSelection, loaded.scenario.bits, decoded);
  ASSERT_TRUE(rejection.has_value());
  EXPECT_NE(rejection->reason.find("out of range"), std::string::npos);
  const auto offMap = decodeAbstraction(good, Cell{-1, 3}, loaded.map.shape(), loaded.codebook(),
                                        Framework::AbstractionSelection, loaded.scenario.bits, decoded);
  ASSERT_TRUE(offMap.has_value());
  EXPECT_NE(offMap->reason.find("off the map"), std::string::npos);
}

TEST_F(InProcessRunTest, TheObserverSeesEveryStepInOrderWithItsPlan) {
  std::vector<StepRecord> seen;
  std::size_t plansFromTheActorsPosition = 0;
  const InProcessResult result = runInProcess(
      loaded_->scenario, loaded_->map, loaded_->codebook(), Framework::AbstractionSelection, 5, kalmanDecoderFactory(),
      [&](ActorAgent& actor, const PlanPacket& plan, const StepRecord& record) {
        EXPECT_EQ(plan.step, static_cast<std::uint32_t>(record.step));
        if (plan.actorPosition == record.actorPosition) ++plansFromTheActorsPosition;
        EXPECT_EQ(actor.step(), record.step + 1);
        seen.push_back(record);
      });
  ASSERT_EQ(seen.size(), result.steps.size());
  EXPECT_EQ(plansFromTheActorsPosition, seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].step, result.steps[i].step);
    EXPECT_EQ(seen[i].actorPosition, result.steps[i].actorPosition);
  }
  // Observing does not change the run: the same steps (timings aside) and the same final estimate.
  const InProcessResult unobserved = run(Framework::AbstractionSelection, 5);
  ASSERT_EQ(unobserved.steps.size(), result.steps.size()) << "observing changed the run";
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    SCOPED_TRACE("step " + std::to_string(i));
    const StepRecord &a = result.steps[i], &b = unobserved.steps[i];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.actorPosition, b.actorPosition);
    EXPECT_EQ(a.goal, b.goal);
    EXPECT_EQ(a.informed, b.informed);
    EXPECT_EQ(a.sensorPosition, b.sensorPosition);
    EXPECT_EQ(a.theta, b.theta);
    EXPECT_EQ(a.k, b.k);
    EXPECT_EQ(a.interval, b.interval);
    EXPECT_EQ(a.bits, b.bits);
    EXPECT_EQ(a.packedBytes, b.packedBytes);
    EXPECT_EQ(a.enteredCost, b.enteredCost);
  }
  EXPECT_EQ(unobserved.finalEstimate, result.finalEstimate);
  EXPECT_EQ(unobserved.summary.accumulatedCost, result.summary.accumulatedCost);
}

// SensorAgent::forceTemplate (the Python Mission's step(template=i)): the forced template is sent
// at that exchange only, the encoder's selection still runs, and a run without it is unchanged.
TEST_F(InProcessRunTest, AForcedTemplateIsSentOnceWhileTheEncoderStillSelects) {
  const Scenario& s = loaded_->scenario;
  struct Pair {
    Pair(const io::LoadedScenario& l)
        : actor(l.scenario, l.map, {&l.codebook()}, Framework::AbstractionSelection, 9),
          sensor(l.scenario, l.map, {&l.codebook()}, Framework::AbstractionSelection, 9),
          channel(sensor),
          loop(actor) {
      loop.addSensor(&channel, LinkStatus::Paired);
    }
    ActorAgent actor;
    SensorAgent sensor;
    InProcessSensorChannel channel;
    ActorLoop loop;
  };
  Pair own(*loaded_), forced(*loaded_);
  const int forcedStep = 3;
  for (int t = 0; t < forcedStep; ++t) {
    const StepRecord a = own.loop.step().record, b = forced.loop.step().record;
    ASSERT_EQ(a.theta, b.theta);
  }
  const StepRecord chosen = own.loop.step().record;
  ASSERT_TRUE(chosen.informed);
  const int other = chosen.theta == 0 ? 1 : 0;
  forced.channel.forceTemplate(other);
  const StepRecord sent = forced.loop.step().record;
  EXPECT_EQ(sent.theta, other);
  EXPECT_EQ(sent.bits, static_cast<long long>(sent.k) * s.bits.value + s.bits.index);
  // The selection ran on the same state: the same J(theta) as the run that sent its own choice.
  EXPECT_EQ(forced.sensor.lastCosts(), own.sensor.lastCosts());
  // Once: the next exchange is the encoder's choice again, the lowest J (ties: the lower index).
  const StepRecord next = forced.loop.step().record;
  ASSERT_TRUE(next.informed);
  const std::vector<double>& costs = forced.sensor.lastCosts();
  EXPECT_EQ(next.theta, std::min_element(costs.begin(), costs.end()) - costs.begin());

  EXPECT_THROW(forced.channel.forceTemplate(loaded_->codebook().size()), std::out_of_range);
  EXPECT_THROW(forced.channel.forceTemplate(-1), std::out_of_range);
  SensorAgent fi(s, loaded_->map, {&loaded_->codebook()}, Framework::FullInformation, 9);
  EXPECT_THROW(fi.forceTemplate(0), std::invalid_argument);
  EXPECT_NO_THROW(fi.forceTemplate(std::nullopt));
}

}  // namespace
}  // namespace mapcomm
