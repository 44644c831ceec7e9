#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "mapcomm/transport/WireCodec.hpp"

using namespace mapcomm;
using namespace mapcomm::transport;

namespace {

const GridShape kGrid{100, 120};

PlanPacket planWithPath(std::vector<Cell> path) {
  PlanPacket plan;
  plan.step = 42;
  plan.actorPosition = path.empty() ? Cell{10, 20} : path.front();
  plan.path = std::move(path);
  plan.appliedSteps = {39, 41};
  plan.finished = false;
  return plan;
}

// A random 4-connected walk of `cells` cells inside kGrid starting at `start`.
std::vector<Cell> randomWalk(Cell start, std::size_t cells, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Cell> path{start};
  const Cell steps[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  while (path.size() < cells) {
    const Cell& d = steps[rng() % 4];
    const Cell next{path.back().row + d.row, path.back().col + d.col};
    if (kGrid.contains(next)) {
      path.push_back(next);
    }
  }
  return path;
}

void expectPlanRoundTrip(const PlanPacket& plan) {
  PlanPacket back;
  const auto error = fromWire(toWire(plan), kGrid, back);
  ASSERT_FALSE(error.has_value()) << *error;
  EXPECT_EQ(back.step, plan.step);
  EXPECT_EQ(back.actorPosition, plan.actorPosition);
  EXPECT_EQ(back.finished, plan.finished);
  EXPECT_EQ(back.appliedSteps, plan.appliedSteps);
  EXPECT_EQ(back.path, plan.path);
}

}  // namespace

// ---- Abstraction ------------------------------------------------------------------------------

TEST(WireCodecAbstraction, RoundTrip) {
  AbstractionPacket packet;
  packet.step = 123456;
  packet.sensorPosition = Cell{99, 119};
  packet.payload = {0x00, 0xff, 0x5a, 0x01};
  const msg::Abstraction sample = toWire(packet);
  EXPECT_EQ(sample.step(), 123456u);
  EXPECT_EQ(sample.sensor_row(), 99);
  EXPECT_EQ(sample.sensor_col(), 119);

  AbstractionPacket back;
  ASSERT_EQ(fromWire(sample, back, kGrid), std::nullopt);
  EXPECT_EQ(back.step, packet.step);
  EXPECT_EQ(back.sensorPosition, packet.sensorPosition);
  EXPECT_EQ(back.payload, packet.payload);
}

TEST(WireCodecAbstraction, PositionOutsideWireRangeThrows) {
  AbstractionPacket packet;
  packet.sensorPosition = Cell{-1, 0};
  EXPECT_THROW(toWire(packet), std::invalid_argument);
  packet.sensorPosition = Cell{0, 65536};
  EXPECT_THROW(toWire(packet), std::invalid_argument);
  packet.sensorPosition = Cell{65535, 65535};
  EXPECT_NO_THROW(toWire(packet));
}

TEST(WireCodecAbstraction, SensorOffTheMapIsMalformedOnlyWithAGrid) {
  msg::Abstraction sample;
  sample.step(3);
  sample.sensor_row(100);  // rows are 0..99
  sample.sensor_col(5);
  AbstractionPacket out;
  const auto error = fromWire(sample, out, kGrid);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("[100, 5]"), std::string::npos) << *error;
  EXPECT_EQ(fromWire(sample, out), std::nullopt);  // no grid: not checked
  EXPECT_EQ(out.sensorPosition, (Cell{100, 5}));
}

// CDR: 4 encapsulation + 4 step + 2 row + 2 col + 4 sequence length + N payload, no padding.
TEST(WireCodecAbstraction, CdrSizeIs16PlusPayload) {
  for (std::size_t n : {0u, 1u, 7u, 338u}) {
    AbstractionPacket packet;
    packet.step = 1;
    packet.sensorPosition = Cell{3, 4};
    packet.payload.assign(n, 0xa5);
    EXPECT_EQ(serializedSize(toWire(packet)), 16 + n) << "payload " << n << " bytes";
  }
}

TEST(WireCodecPlan, CdrSizeFollowsLayout) {
  // 4 encapsulation + 4 step + 2 + 2 position + 1 finished + 1 pad + 2 path_length
  // + 4 + M moves + pad to 4 + 4 + 4 * S applied steps.
  const PlanPacket plan = planWithPath({{5, 5}, {5, 6}, {6, 6}, {7, 6}, {7, 5}, {7, 4}});  // 5 moves: 2 bytes
  const std::size_t expected = 4 + 4 + 2 + 2 + 1 + 1 + 2 + 4 + 2 + 2 + 4 + 4 * plan.appliedSteps.size();
  EXPECT_EQ(serializedSize(toWire(plan)), expected);
}

// ---- Plan -------------------------------------------------------------------------------------

TEST(WireCodecPlan, MovesArePackedMsbFirst) {
  // up, down, left, right = 0, 1, 2, 3 -> 00 01 10 11; then right, up -> 11 00 (+ 0000 padding).
  const PlanPacket plan = planWithPath({{5, 5}, {4, 5}, {5, 5}, {5, 4}, {5, 5}, {5, 6}, {4, 6}});
  const msg::Plan sample = toWire(plan);
  EXPECT_EQ(sample.path_length(), 7);
  ASSERT_EQ(sample.path_moves().size(), 2u);
  EXPECT_EQ(sample.path_moves()[0], 0x1b);
  EXPECT_EQ(sample.path_moves()[1], 0xc0);
  EXPECT_EQ(sample.actor_row(), 5);
  EXPECT_EQ(sample.actor_col(), 5);
}

TEST(WireCodecPlan, EmptyAndSingleCellPaths) {
  const msg::Plan empty = toWire(planWithPath({}));
  EXPECT_EQ(empty.path_length(), 0);
  EXPECT_TRUE(empty.path_moves().empty());
  expectPlanRoundTrip(planWithPath({}));

  const msg::Plan single = toWire(planWithPath({{8, 9}}));
  EXPECT_EQ(single.path_length(), 1);
  EXPECT_TRUE(single.path_moves().empty());
  expectPlanRoundTrip(planWithPath({{8, 9}}));
}

TEST(WireCodecPlan, RoundTripsOfManyLengths) {
  for (std::size_t cells : {2u, 3u, 4u, 5u, 6u, 9u, 64u, 1001u}) {
    SCOPED_TRACE("cells " + std::to_string(cells));
    PlanPacket plan = planWithPath(randomWalk({50, 60}, cells, static_cast<unsigned>(cells)));
    plan.finished = cells % 2 == 0;
    expectPlanRoundTrip(plan);
    EXPECT_EQ(toWire(plan).path_moves().size(), (cells - 1 + 3) / 4);
  }
}

TEST(WireCodecPlan, PathAlongTheMapBorderRoundTrips) {
  expectPlanRoundTrip(planWithPath({{0, 0}, {0, 1}, {1, 1}, {1, 0}, {0, 0}}));
  expectPlanRoundTrip(planWithPath({{99, 119}, {98, 119}, {98, 118}, {99, 118}}));
}

TEST(WireCodecPlan, EncodingPreconditionsThrow) {
  PlanPacket notFromActor = planWithPath({{5, 5}, {5, 6}});
  notFromActor.actorPosition = Cell{5, 6};
  EXPECT_THROW(toWire(notFromActor), std::invalid_argument);

  EXPECT_THROW(toWire(planWithPath({{5, 5}, {6, 6}})), std::invalid_argument);  // diagonal
  EXPECT_THROW(toWire(planWithPath({{5, 5}, {5, 5}})), std::invalid_argument);  // no move
  EXPECT_THROW(toWire(planWithPath({{5, 5}, {5, 7}})), std::invalid_argument);  // jump

  PlanPacket negative = planWithPath({});
  negative.actorPosition = Cell{-1, 3};
  EXPECT_THROW(toWire(negative), std::invalid_argument);

  std::vector<Cell> tooLong;
  for (int i = 0; i < 65536; ++i) {
    tooLong.push_back(Cell{i % 2, 0});  // up/down forever: connected, but 65536 cells
  }
  EXPECT_THROW(toWire(planWithPath(tooLong)), std::invalid_argument);
}

TEST(WireCodecPlan, MalformedSamplesAreRejected) {
  const msg::Plan good = toWire(planWithPath({{5, 5}, {5, 6}, {5, 7}, {6, 7}, {7, 7}, {7, 8}}));  // 5 moves
  PlanPacket out;
  ASSERT_EQ(fromWire(good, kGrid, out), std::nullopt);

  struct Case {
    const char* name;
    msg::Plan sample;
    const char* expectedText;
  };
  std::vector<Case> cases;
  {
    msg::Plan s = good;
    s.path_length(10);  // 9 moves need 3 bytes, 2 given
    cases.push_back({"path_length too large", s, "path_moves bytes"});
  }
  {
    msg::Plan s = good;
    s.path_length(2);  // 1 move needs 1 byte, 2 given
    cases.push_back({"path_length too small", s, "path_moves bytes"});
  }
  {
    msg::Plan s = good;
    s.path_length(0);  // no path but move bytes
    cases.push_back({"moves without path", s, "path_moves bytes"});
  }
  {
    msg::Plan s = good;
    s.path_moves().push_back(0);
    cases.push_back({"extra move byte", s, "path_moves bytes"});
  }
  {
    msg::Plan s = good;
    s.path_moves().back() |= 0x01;  // 5 moves: the last 6 bits of byte 2 are padding
    cases.push_back({"padding bits set", s, "padding"});
  }
  {
    msg::Plan s = good;
    s.actor_row(100);
    cases.push_back({"actor off the map", s, "actor position"});
  }
  {
    msg::Plan s = toWire(planWithPath({{0, 3}, {0, 4}}));
    s.path_moves()[0] = 0x00;  // "up" from row 0
    cases.push_back({"path leaves the map", s, "path cell 1 [-1, 3]"});
  }
  {
    msg::Plan s = toWire(planWithPath({{99, 3}, {98, 3}}));
    s.path_moves()[0] = 0x40;  // "down" from the last row
    cases.push_back({"path leaves the map at the bottom", s, "[100, 3]"});
  }
  for (const Case& c : cases) {
    const auto error = fromWire(c.sample, kGrid, out);
    ASSERT_TRUE(error.has_value()) << c.name;
    EXPECT_NE(error->find(c.expectedText), std::string::npos) << c.name << ": " << *error;
    EXPECT_NE(error->find("plan step 42"), std::string::npos) << c.name << ": " << *error;
  }
}

// ---- Hello ------------------------------------------------------------------------------------

TEST(WireCodecHello, RoundTripAndRoleCheck) {
  HelloInfo hello{"sensor", "scenario 1", 0xdeadbeefcafef00dULL, "fi", 4294967295u, 17u};
  HelloInfo back;
  ASSERT_EQ(fromWire(toWire(hello), back), std::nullopt);
  EXPECT_EQ(back, hello);

  hello.role = "robot";
  const auto error = fromWire(toWire(hello), back);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("robot"), std::string::npos) << *error;
}
