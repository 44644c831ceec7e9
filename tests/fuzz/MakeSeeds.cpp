// Writes the binary seed inputs of the fuzz corpora (tests/fuzz/<name>/corpus/): plan bodies,
// abstraction payloads, CDR samples and map images, made with the project's own encoders so that
// they are valid, plus a few edge cases. The text corpora (scenario_yaml, codebook) are written by
// hand. Not part of the build by default: `cmake --build build --target mapcomm_fuzz_seeds`, then
// `build/bin/mapcomm_fuzz_seeds tests/fuzz`. The harness comments describe each input layout.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <opencv2/imgcodecs.hpp>

#include "mapcomm/core/ActorAgent.hpp"
#include "mapcomm/core/SensorAgent.hpp"
#include "mapcomm/core/Codebook.hpp"
#include "mapcomm/core/PlanCoding.hpp"
#include "mapcomm/io/MapImage.hpp"
#include "mapcomm/transport/WireCodec.hpp"
#include "mapcommPubSubTypes.h"

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

namespace {

fs::path root;

void write(const std::string& harness, const std::string& name, const Bytes& bytes) {
  const fs::path folder = root / harness / "corpus";
  fs::create_directories(folder);
  std::ofstream out(folder / name, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// --- plan_body: 2 bytes of step (big-endian), then the body; grid 24 x 32, reference below.
std::vector<mapcomm::Cell> reference() {  // the harness's reference path (plan_body/Fuzz.cpp)
  std::vector<mapcomm::Cell> cells;
  mapcomm::Cell c{3, 2};
  cells.push_back(c);
  for (int i = 0; i < 20; ++i) cells.push_back(c = {c.row, c.col + 1});
  for (int i = 0; i < 12; ++i) cells.push_back(c = {c.row + 1, c.col});
  for (int i = 0; i < 7; ++i) cells.push_back(c = {c.row, c.col - 1});
  return cells;
}

void planSeed(const std::string& name, const mapcomm::PlanPacket& plan, const std::vector<mapcomm::Cell>* ref) {
  const mapcomm::GridShape grid{24, 32};
  Bytes bytes{static_cast<std::uint8_t>(plan.step >> 8), static_cast<std::uint8_t>(plan.step & 0xFF)};
  const Bytes body = mapcomm::encodePlanBody(plan, ref, grid);
  bytes.insert(bytes.end(), body.begin(), body.end());
  write("plan_body", name, bytes);
}

void planSeeds() {
  const std::vector<mapcomm::Cell> ref = reference();
  mapcomm::PlanPacket plan;
  plan.step = 10;
  plan.actorPosition = ref.front();
  plan.path = ref;
  planSeed("full-path", plan, nullptr);
  plan.ackedStep = 8;
  plan.path.assign(ref.begin() + 3, ref.end());
  plan.actorPosition = plan.path.front();
  planSeed("delta-advance", plan, &ref);
  // A replanned stretch: leave the reference at cell 10 of the path, detour one row down, rejoin.
  std::vector<mapcomm::Cell> detour(ref.begin() + 3, ref.begin() + 10);
  const mapcomm::Cell last = detour.back();
  detour.push_back({last.row + 1, last.col});
  detour.push_back({last.row + 1, last.col + 1});
  detour.push_back({last.row + 1, last.col + 2});
  detour.push_back({last.row, last.col + 2});
  detour.insert(detour.end(), ref.begin() + 12, ref.end());
  plan.path = detour;
  planSeed("delta-splice", plan, &ref);
  plan.path.clear();
  plan.ackedStep = 9;
  planSeed("no-path-acked-odd", plan, nullptr);
  plan.finished = true;
  plan.ackedStep.reset();
  planSeed("finished", plan, nullptr);
  write("plan_body", "empty-body", Bytes{0, 5});
  write("plan_body", "truncated", Bytes{0, 10, 0xE0});
}

// --- abstraction_payload: framework byte (even AS, odd FI), sensor row, column, payload.
void abstractionSeeds() {
  const mapcomm::Codebook book =
      mapcomm::Codebook::load(MAPCOMM_SOURCE_DIR "/scenarios/templates/sensor7x7-10.txt");
  const mapcomm::GridShape grid{20, 24};
  const mapcomm::BitParams bits{12, 4};
  struct Case {
    std::string name;
    int theta;
    mapcomm::Cell at;
    bool fi;
  };
  const std::vector<Case> cases = {{"as-centre-theta0", 0, {10, 12}, false},
                                   {"as-centre-theta1", 1, {10, 12}, false},
                                   {"as-corner-theta2", 2, {0, 0}, false},
                                   {"as-edge-last", book.size() - 1, {19, 5}, false},
                                   {"fi-corner", book.fullResolutionIndex(), {19, 23}, true}};
  for (const Case& c : cases) {
    const auto rows = mapcomm::abstractionRows(grid, book, c.theta, c.at);
    std::vector<std::uint32_t> codes;
    for (std::size_t i = 0; i < rows.size(); ++i) codes.push_back(static_cast<std::uint32_t>((i * 997) % 4096));
    const mapcomm::Framework fw = c.fi ? mapcomm::Framework::FullInformation : mapcomm::Framework::AbstractionSelection;
    Bytes bytes{static_cast<std::uint8_t>(c.fi ? 1 : 0), static_cast<std::uint8_t>(c.at.row),
                static_cast<std::uint8_t>(c.at.col)};
    const Bytes payload = mapcomm::encodePayload(c.theta, codes, fw, bits);
    bytes.insert(bytes.end(), payload.begin(), payload.end());
    write("abstraction_payload", c.name, bytes);
  }
  write("abstraction_payload", "bye", Bytes{0, 10, 12});
  write("abstraction_payload", "theta-out-of-range", Bytes{0, 10, 12, 0xF0, 0, 0});
}

// --- wire_*: serialized samples as DDS carries them.
template <typename PubSubType, typename Sample>
Bytes serialize(const Sample& sample) {
  PubSubType type;
  void* data = const_cast<Sample*>(&sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) throw std::runtime_error("serialize failed");
  return Bytes(payload.data, payload.data + payload.length);
}

void wireSeeds() {
  mapcomm::transport::HelloInfo hello;
  hello.nonce = 0x12345678;
  hello.scenarioHash = 0x0123456789ABCDEFULL;
  hello.seed = 1;
  hello.role = "actor";
  hello.framework = "as";
  hello.scenarioName = "mars";
  write("wire_hello", "actor-looking", serialize<mapcomm::msg::HelloPubSubType>(mapcomm::transport::toWire(hello)));
  hello.role = "sensor";
  hello.framework = "asw";
  hello.partnerNonce = 0x9ABC;
  hello.step = 17;
  hello.sessionName = "pair-a";
  write("wire_hello", "sensor-paired", serialize<mapcomm::msg::HelloPubSubType>(mapcomm::transport::toWire(hello)));
  hello.nonce = 0;
  write("wire_hello", "nonce-zero", serialize<mapcomm::msg::HelloPubSubType>(mapcomm::transport::toWire(hello)));
  hello.nonce = 7;
  hello.role = "rover";
  write("wire_hello", "bad-role", serialize<mapcomm::msg::HelloPubSubType>(mapcomm::transport::toWire(hello)));
  Bytes truncated = serialize<mapcomm::msg::HelloPubSubType>(mapcomm::transport::toWire(hello));
  truncated.resize(truncated.size() / 2);
  write("wire_hello", "truncated", truncated);
  hello.role = "test";  // once accepted by every participant; refused since
  write("wire_hello", "test-role", serialize<mapcomm::msg::HelloPubSubType>(mapcomm::transport::toWire(hello)));

  mapcomm::AbstractionPacket packet;
  packet.step = 3;
  packet.payload = {0x12, 0x34, 0x56, 0x78, 0x9A};
  write("wire_abstraction", "payload5", serialize<mapcomm::msg::AbstractionPubSubType>(mapcomm::transport::toWire(42, packet)));
  packet.payload.clear();
  write("wire_abstraction", "bye", serialize<mapcomm::msg::AbstractionPubSubType>(mapcomm::transport::toWire(42, packet)));
  // Encapsulation big-endian (0x00 0x00), session 1, step 2, a sequence claiming 2^30 octets.
  write("wire_abstraction", "length-too-big", Bytes{0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0x40, 0, 0, 0, 1, 2});

  mapcomm::PlanFrame frame;
  frame.step = 4;
  frame.body = {0x5A, 0xA5, 0x00};
  write("wire_plan", "body3", serialize<mapcomm::msg::PlanPubSubType>(mapcomm::transport::toWire(42, frame)));
  frame.body.clear();
  write("wire_plan", "empty-body", serialize<mapcomm::msg::PlanPubSubType>(mapcomm::transport::toWire(42, frame)));
  write("wire_plan", "header-only", Bytes{0, 1, 0, 0});
}

// --- map_png: small images.
void mapSeeds() {
  const fs::path folder = root / "map_png" / "corpus";
  fs::create_directories(folder);
  std::vector<double> values;
  for (int i = 0; i < 6 * 5; ++i) values.push_back((i % 7) / 6.0);
  mapcomm::io::saveMapImage((folder / "gray16-6x5.png").string(), mapcomm::GridMap({6, 5}, values));
  cv::Mat gray8(3, 4, CV_8UC1, cv::Scalar(200));
  cv::imwrite((folder / "gray8-3x4.png").string(), gray8);
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(0));
  cv::imwrite((folder / "gray8-1x1.png").string(), one);
  cv::Mat colour(2, 2, CV_8UC3, cv::Scalar(1, 2, 3));
  cv::imwrite((folder / "rgb-2x2.png").string(), colour);
  std::ifstream in(folder / "gray16-6x5.png", std::ios::binary);
  Bytes png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  png.resize(png.size() / 2);
  write("map_png", "truncated", png);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " tests/fuzz\n";
    return 2;
  }
  root = argv[1];
  planSeeds();
  abstractionSeeds();
  wireSeeds();
  mapSeeds();
  std::cout << "seeds written under " << root << "\n";
  return 0;
}
