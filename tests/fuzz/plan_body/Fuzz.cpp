// Fuzzes decodePlanBody (common/core/PlanCoding.hpp), the Sensor's decoder of the plan body.
// Input: 2 bytes of plan step (big-endian), then the body. The grid is 24 x 32; the Sensor holds
// the reference plan of every even step (a fixed 4-connected path of 40 cells), so deltas against
// an odd step exercise the "does not hold" rejection.
// Checks on an accepted body: the path starts at the actor position, stays on the grid and is
// 4-connected, the acknowledged step is before the plan step, and encoding the decoded plan
// (full or delta, whichever is smaller) decodes to the same plan.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "../FuzzSupport.hpp"
#include "mapcomm/core/PlanCoding.hpp"

namespace {

const mapcomm::GridShape kGrid{24, 32};

const std::vector<mapcomm::Cell>& referencePath() {
  static const std::vector<mapcomm::Cell> path = [] {
    std::vector<mapcomm::Cell> cells;
    mapcomm::Cell c{3, 2};
    cells.push_back(c);
    for (int i = 0; i < 20; ++i) cells.push_back(c = {c.row, c.col + 1});  // east along row 3
    for (int i = 0; i < 12; ++i) cells.push_back(c = {c.row + 1, c.col});  // south
    for (int i = 0; i < 7; ++i) cells.push_back(c = {c.row, c.col - 1});   // back west
    return cells;
  }();
  return path;
}

const std::vector<mapcomm::Cell>* referenceFor(std::uint32_t step) {
  return step % 2 == 0 ? &referencePath() : nullptr;
}

bool samePlan(const mapcomm::PlanPacket& a, const mapcomm::PlanPacket& b) {
  return a.step == b.step && a.actorPosition == b.actorPosition && a.path == b.path && a.ackedStep == b.ackedStep &&
         a.finished == b.finished;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  mapcomm::PlanFrame frame;
  frame.step = static_cast<std::uint32_t>(data[0]) << 8 | data[1];
  frame.body.assign(data + 2, data + size);
  mapcomm::PlanPacket plan;
  if (mapcomm::decodePlanBody(frame, kGrid, referenceFor, plan)) return 0;  // rejected: fine

  FUZZ_CHECK(plan.step == frame.step);
  if (plan.ackedStep) FUZZ_CHECK(*plan.ackedStep < plan.step);
  FUZZ_CHECK(kGrid.contains(plan.actorPosition));
  if (!plan.path.empty()) FUZZ_CHECK(plan.path.front() == plan.actorPosition);
  for (std::size_t i = 0; i < plan.path.size(); ++i) {
    FUZZ_CHECK(kGrid.contains(plan.path[i]));
    if (i > 0)
      FUZZ_CHECK(std::abs(plan.path[i].row - plan.path[i - 1].row) + std::abs(plan.path[i].col - plan.path[i - 1].col) == 1);
  }

  const std::vector<mapcomm::Cell>* reference = plan.ackedStep ? referenceFor(*plan.ackedStep) : nullptr;
  mapcomm::PlanFrame again{plan.step, mapcomm::encodePlanBody(plan, reference, kGrid)};
  mapcomm::PlanPacket roundTrip;
  FUZZ_CHECK(!mapcomm::decodePlanBody(again, kGrid, referenceFor, roundTrip));
  FUZZ_CHECK(samePlan(plan, roundTrip));
  mapcomm::fuzz::markAccepted();
  return 0;
}
