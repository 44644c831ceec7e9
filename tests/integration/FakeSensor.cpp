// A test publisher that plays the Sensor (the real SensorAgent behind a real DdsSession) in one
// of three modes:
//   inject N       every 5th step, before the valid abstraction, a template index out of range,
//                  a payload length that does not match the template, a sensor position off the
//                  map, a step out of order, and after it a duplicate; prints how many it
//                  injected (the Actor must reject and count each and end as a clean run).
//   die-after N    sends N abstractions, then kills itself with SIGKILL (a Sensor that crashes).
//   pause-after N  sends N abstractions, then stays alive and silent until killed.
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>
#include <random>

#include "mapcomm/core/Agents.hpp"
#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/transport/DdsSession.hpp"
#include "mapcomm/transport/WireCodec.hpp"

using namespace mapcomm;
using namespace std::chrono;

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: mapcomm-fake-sensor SCENARIO SEED DOMAIN inject|die-after|pause-after N [--set k=v ...]\n";
    return 2;
  }
  const std::string mode = argv[4];
  const std::uint32_t limit = static_cast<std::uint32_t>(std::stoul(argv[5]));
  std::vector<std::string> overrides;
  for (int i = 6; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--set") overrides.push_back(argv[i + 1]);
  const io::LoadedScenario loaded = io::loadScenario(argv[1], overrides);
  const std::uint32_t seed = static_cast<std::uint32_t>(std::stoul(argv[2]));
  transport::DdsConfig config = transport::resolveDdsConfig({std::string(argv[3]), std::nullopt, std::nullopt});
  transport::DdsSession session(transport::Role::Sensor, config);
  SensorAgent sensor(loaded.scenario, loaded.map, loaded.codebook, Framework::AbstractionSelection, seed);
  transport::HelloInfo hello{"sensor", loaded.scenario.name, loaded.hash, "as", seed, 7};
  session.sendHello(hello);
  transport::HelloInfo peer;
  if (session.receiveHello(peer, seconds(30)).code != transport::ReceiveCode::Ok) return 3;
  session.waitForMatch(seconds(30));
  const GridShape grid = loaded.map.shape();
  int injected = 0;
  for (std::uint32_t step = 0; step < static_cast<std::uint32_t>(sensor.horizon());) {
    PlanPacket plan;
    const auto status = session.receivePlan(plan, grid, seconds(30));
    if (status.code == transport::ReceiveCode::Timeout) return 3;
    if (!status.ok() || plan.finished) break;
    if (sensor.checkPlan(plan, step)) continue;
    if (mode != "inject" && step == limit) {
      if (mode == "die-after") std::raise(SIGKILL);
      std::this_thread::sleep_for(seconds(600));  // silent; the test kills it
    }
    const AbstractionPacket good = sensor.respond(plan);
    const bool injectNow = mode == "inject" && step % 5 == 1;
    if (injectNow) {
      AbstractionPacket bad = good;
      bad.payload.assign(bytesForBits(loaded.scenario.bits.index + loaded.scenario.bits.value), 0);
      bad.payload[0] = 0xF0;  // template index 15: the 7 x 7 codebook has 10
      session.sendAbstraction(bad);
      bad = good;
      bad.payload.push_back(0);  // one byte too long for its template
      session.sendAbstraction(bad);
      msg::Abstraction offMap = transport::toWire(good);
      offMap.sensor_row(static_cast<std::uint16_t>(grid.rows + 3));
      session.writeRawAbstraction(offMap);
      bad = good;
      bad.step = step + 7;  // out of order
      session.sendAbstraction(bad);
      injected += 4;
    }
    session.sendAbstraction(good);
    if (injectNow) {
      session.sendAbstraction(good);  // duplicate, after the Actor applied the original
      ++injected;
    }
    ++step;
  }
  session.flush(milliseconds(2000));
  std::cout << "injected " << injected << std::endl;
  return 0;
}
