// A test publisher that plays the Sensor (the real SensorAgent behind a real DdsSession and the
// real handshake) in one of three modes:
//   inject N       every 5th step, before the valid abstraction, a template index out of range,
//                  a payload length that does not match the template, a step from the future and
//                  a sample with another session id; after it, a duplicate. Prints how many it
//                  injected of each kind (the Actor must reject / ignore and count each, and end
//                  as a clean run).
//   die-after N    answers N plans, then kills itself with SIGKILL (a Sensor that crashes).
//   pause-after N  answers N plans, then stays alive and silent until killed.
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>

#include "DdsSessionTestAccess.hpp"
#include "mapcomm/core/SensorAgent.hpp"
#include "mapcomm/core/BitPacking.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/transport/Handshake.hpp"
#include "mapcomm/transport/WireCodec.hpp"

using namespace mapcomm;
using namespace std::chrono;
using transport::Wait;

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
  transport::DdsOverrides ddsOverrides;
  ddsOverrides.domain = std::string(argv[3]);
  transport::DdsConfig config = transport::resolveDdsConfig(ddsOverrides);
  transport::DdsSession session(transport::Role::Sensor, config);
  SensorAgent sensor(loaded.scenario, loaded.map, {&loaded.codebook()}, Framework::AbstractionSelection, seed);
  const transport::HandshakeResult paired = transport::handshake(
      session, transport::makeHello("sensor", loaded.scenario.name, loaded.hash, "as", seed), Wait::atMost(seconds(30)));
  if (paired.outcome != transport::HandshakeOutcome::Accepted) return 3;
  int rejectable = 0, duplicates = 0, foreign = 0;
  std::optional<AbstractionPacket> answered;
  for (;;) {
    PlanFrame frame;
    if (session.receivePlan(frame, Wait::atMost(seconds(30))).code != transport::ReceiveCode::Ok) return 3;
    PlanPacket plan;
    if (sensor.decodePlan(frame, plan)) continue;
    if (plan.finished) {
      session.sendAbstraction(AbstractionPacket{plan.step, {}});
      break;
    }
    if (answered && plan.step == answered->step) {
      // The Actor resent its plan (a slow turn on a loaded host): it has the original by now or
      // gets it first, so this answer is one more duplicate for it to count.
      session.sendAbstraction(*answered);
      if (mode == "inject") ++duplicates;
      continue;
    }
    if (plan.step >= static_cast<std::uint32_t>(sensor.horizon())) continue;
    if (mode != "inject" && plan.step == limit) {
      if (mode == "die-after") std::raise(SIGKILL);
      std::this_thread::sleep_for(seconds(600));  // silent; the test kills it
    }
    const AbstractionPacket good = sensor.respond(plan);
    const bool injectNow = mode == "inject" && plan.step % 5 == 1;
    if (injectNow) {
      AbstractionPacket bad = good;
      bad.payload.assign(bytesForBits(loaded.scenario.bits.index + loaded.scenario.bits.value), 0);
      bad.payload[0] = 0xF0;  // template index 15: the 7 x 7 codebook has 10
      session.sendAbstraction(bad);
      bad = good;
      bad.payload.push_back(0);  // one byte too long for its template
      session.sendAbstraction(bad);
      bad = good;
      bad.step = plan.step + 7;  // from the future
      session.sendAbstraction(bad);
      rejectable += 3;
      transport::DdsSessionTestAccess::writeRawAbstraction(session, transport::toWire(paired.session ^ 0x5a5a5a5au, good));
      ++foreign;
    }
    session.sendAbstraction(good);
    answered = good;
    if (injectNow) {
      std::this_thread::sleep_for(milliseconds(20));  // after the Actor applied the original
      session.sendAbstraction(good);
      ++duplicates;
    }
  }
  std::cout << "rejectable " << rejectable << "\nduplicates " << duplicates << "\nforeign " << foreign << std::endl;
  return 0;
}
