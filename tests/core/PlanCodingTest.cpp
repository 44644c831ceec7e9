// The plan body (docs/protocol.md): Elias-gamma codes, and round trips of random plans against
// random references, in full and as deltas; hostile bodies are rejected or decode to a valid path.
#include <gtest/gtest.h>

#include <random>

#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/core/PlanCoding.hpp"

namespace mapcomm {
namespace {

const GridShape kGrid{23, 37};

// A random 4-connected walk of `cells` cells on kGrid from `start` (it may revisit cells).
std::vector<Cell> randomWalk(std::mt19937& rng, Cell start, std::size_t cells) {
  std::vector<Cell> path{start};
  std::uniform_int_distribution<int> pick(0, 3);
  while (path.size() < cells) {
    const Cell next = applyMove(path.back(), static_cast<Move>(pick(rng)));
    if (kGrid.contains(next)) path.push_back(next);
  }
  return path;
}

Cell randomCell(std::mt19937& rng) {
  return Cell{std::uniform_int_distribution<int>(0, kGrid.rows - 1)(rng),
              std::uniform_int_distribution<int>(0, kGrid.cols - 1)(rng)};
}

// `reference` edited the way a replanning rover edits its plan: advanced, and one stretch replaced
// by a detour that rejoins it (or a new ending).
std::vector<Cell> editedPlan(std::mt19937& rng, const std::vector<Cell>& reference) {
  const std::size_t advance = std::uniform_int_distribution<std::size_t>(0, std::min<std::size_t>(3, reference.size() - 1))(rng);
  std::vector<Cell> path(reference.begin() + static_cast<std::ptrdiff_t>(advance), reference.end());
  if (path.size() < 3 || rng() % 4 == 0) return path;
  const std::size_t cut = std::uniform_int_distribution<std::size_t>(1, path.size() - 1)(rng);
  std::vector<Cell> detour = randomWalk(rng, path[cut - 1], 2 + rng() % 6);
  std::vector<Cell> edited(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(cut));
  edited.insert(edited.end(), detour.begin() + 1, detour.end());
  return edited;  // a new ending: the goal moved, or the path was cut short
}

struct Held {
  std::vector<Cell> path;
  std::uint32_t step = 0;
  const std::vector<Cell>* operator()(std::uint32_t s) const { return s == step ? &path : nullptr; }
};

PlanPacket roundTrip(const PlanPacket& plan, const Held& held, std::size_t* bytes = nullptr) {
  const PlanFrame frame{plan.step, encodePlanBody(plan, plan.ackedStep ? &held.path : nullptr, kGrid)};
  if (bytes) *bytes = frame.body.size();
  PlanPacket out;
  const auto rejection = decodePlanBody(frame, kGrid, std::cref(held), out);
  EXPECT_FALSE(rejection.has_value()) << rejection->reason;
  return out;
}

void expectSame(const PlanPacket& a, const PlanPacket& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.actorPosition, b.actorPosition);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.ackedStep, b.ackedStep);
  EXPECT_EQ(a.finished, b.finished);
}

TEST(BitPackingTest, GammaCodesRoundTripWithTheirLengths) {
  std::vector<std::uint32_t> values{1, 2, 3, 4, 7, 8, 255, 256, 65535, 65536, 0x7fffffffu, 0x80000000u, 0xffffffffu};
  std::mt19937 rng(5);
  for (int i = 0; i < 500; ++i) values.push_back(1 + rng() % 100000);
  BitWriter writer;
  long long expectedBits = 0;
  for (std::uint32_t v : values) {
    writer.writeGamma(v);
    expectedBits += gammaBits(v);
  }
  EXPECT_EQ(writer.bitCount(), expectedBits);
  EXPECT_EQ(gammaBits(1), 1);
  EXPECT_EQ(gammaBits(2), 3);
  EXPECT_EQ(gammaBits(4), 5);
  EXPECT_EQ(gammaBits(0xffffffffu), 63);
  BitReader reader(writer.bytes());
  for (std::uint32_t v : values) {
    std::uint32_t back = 0;
    ASSERT_TRUE(reader.readGamma(back));
    EXPECT_EQ(back, v);
  }
  EXPECT_TRUE(reader.atPadding());
}

TEST(BitPackingTest, FixedWidthFieldsRoundTripMsbFirstAndPadWithZeros) {
  BitWriter writer;
  writer.write(0b101, 3);
  writer.write(0xABCD, 16);
  writer.write(1, 1);
  ASSERT_EQ(writer.bytes().size(), 3u);
  EXPECT_EQ(writer.bytes()[0], 0b10110101);  // 101 then the top 5 bits of 0xABCD (10101)
  BitReader reader(writer.bytes());
  std::uint32_t a = 0, b = 0, c = 0, d = 0;
  ASSERT_TRUE(reader.read(3, a) && reader.read(16, b) && reader.read(1, c));
  EXPECT_EQ(a, 0b101u);
  EXPECT_EQ(b, 0xABCDu);
  EXPECT_EQ(c, 1u);
  EXPECT_TRUE(reader.atPadding());
  EXPECT_FALSE(reader.read(5, d));  // 4 bits left
  EXPECT_EQ(bitsForCount(1), 0);
  EXPECT_EQ(bitsForCount(2), 1);
  EXPECT_EQ(bitsForCount(256), 8);
  EXPECT_EQ(bitsForCount(257), 9);
}

TEST(PlanCodingTest, AdvancedByOneMoveCostsOneByte) {
  std::mt19937 rng(1);
  Held held{randomWalk(rng, Cell{5, 5}, 120), 40};
  PlanPacket plan;
  plan.step = 41;
  plan.ackedStep = 40;
  plan.path.assign(held.path.begin() + 1, held.path.end());
  plan.actorPosition = plan.path.front();
  std::size_t bytes = 0;
  expectSame(roundTrip(plan, held, &bytes), plan);
  EXPECT_EQ(bytes, 1u);
}

TEST(PlanCodingTest, RandomPlansRoundTripAndDeltasAreNeverLargerThanFull) {
  std::mt19937 rng(2);
  int deltasSmaller = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Held held{randomWalk(rng, randomCell(rng), 1 + rng() % 200), static_cast<std::uint32_t>(rng() % 500)};
    PlanPacket plan;
    plan.step = held.step + 1 + static_cast<std::uint32_t>(rng() % 3);
    plan.finished = rng() % 10 == 0;
    const int kind = static_cast<int>(rng() % 4);
    if (kind == 0) plan.path = randomWalk(rng, randomCell(rng), 1 + rng() % 150);  // unrelated
    if (kind == 1) plan.path = editedPlan(rng, held.path);
    if (kind == 2) plan.path.assign(held.path.begin() + static_cast<std::ptrdiff_t>(rng() % held.path.size()), held.path.end());
    // kind 3: no path (stuck, or finished)
    plan.actorPosition = plan.path.empty() ? randomCell(rng) : plan.path.front();
    if (rng() % 5 != 0) plan.ackedStep = held.step;
    std::size_t bytes = 0;
    expectSame(roundTrip(plan, held, &bytes), plan);
    PlanPacket unacked = plan;
    unacked.ackedStep.reset();
    std::size_t fullBytes = 0;
    expectSame(roundTrip(unacked, held, &fullBytes), unacked);
    EXPECT_LE(bytes, fullBytes + 1);  // + the acknowledgement's own bits
    if (bytes < fullBytes) ++deltasSmaller;
  }
  EXPECT_GT(deltasSmaller, 1000);
}

TEST(PlanCodingTest, DeltaAgainstAPlanTheReceiverDoesNotHoldIsRejected) {
  std::mt19937 rng(3);
  Held held{randomWalk(rng, Cell{1, 1}, 50), 9};
  PlanPacket plan;
  plan.step = 10;
  plan.ackedStep = 9;
  plan.path.assign(held.path.begin() + 1, held.path.end());
  plan.actorPosition = plan.path.front();
  const PlanFrame frame{10, encodePlanBody(plan, &held.path, kGrid)};
  Held other{held.path, 8};
  PlanPacket out;
  const auto rejection = decodePlanBody(frame, kGrid, std::cref(other), out);
  ASSERT_TRUE(rejection.has_value());
  EXPECT_NE(rejection->reason.find("does not hold"), std::string::npos);
}

TEST(PlanCodingTest, HostileBodiesAreRejectedOrDecodeToAPathOnTheMap) {
  std::mt19937 rng(4);
  Held held{randomWalk(rng, Cell{3, 3}, 80), 0};
  int rejected = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    PlanFrame frame{1 + static_cast<std::uint32_t>(rng() % 4), std::vector<std::uint8_t>(rng() % 24)};
    for (auto& byte : frame.body) byte = static_cast<std::uint8_t>(rng());
    PlanPacket out;
    if (decodePlanBody(frame, kGrid, std::cref(held), out)) {
      ++rejected;
      continue;
    }
    ASSERT_TRUE(kGrid.contains(out.actorPosition));
    if (!out.path.empty()) {
      ASSERT_EQ(out.path.front(), out.actorPosition);
    }
    for (std::size_t i = 0; i < out.path.size(); ++i) {
      ASSERT_TRUE(kGrid.contains(out.path[i]));
      if (i > 0) {
        ASSERT_EQ(std::abs(out.path[i].row - out.path[i - 1].row) + std::abs(out.path[i].col - out.path[i - 1].col), 1);
      }
    }
    if (out.ackedStep) {
      ASSERT_LT(*out.ackedStep, frame.step);
    }
  }
  // Both sides: random bytes are mostly refused, but a decoder that refused every body (or
  // accepted every one) fails here. Seed 4 gives 65 accepted bodies, each checked above.
  EXPECT_GT(rejected, 10000);
  EXPECT_GE(20000 - rejected, 30) << "accepted bodies: too few reached the checks above";
  PlanPacket out;
  EXPECT_TRUE(decodePlanBody(PlanFrame{3, {}}, kGrid, std::cref(held), out).has_value());
}

TEST(PlanCodingTest, EncodingABrokenPlanIsAProgrammingError) {
  PlanPacket plan;
  plan.step = 2;
  plan.actorPosition = Cell{0, 0};
  plan.path = {Cell{0, 0}, Cell{1, 1}};
  EXPECT_THROW(encodePlanBody(plan, nullptr, kGrid), std::invalid_argument);
  plan.path = {Cell{0, 1}};
  EXPECT_THROW(encodePlanBody(plan, nullptr, kGrid), std::invalid_argument);
  plan.path.clear();
  plan.ackedStep = 2;
  EXPECT_THROW(encodePlanBody(plan, nullptr, kGrid), std::invalid_argument);
}

}  // namespace
}  // namespace mapcomm
