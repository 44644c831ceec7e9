// The live view's cost to the control loop, without DDS's noise: the Mars AS run in one process
// (the same agents as the two-process run), alternately without a view, with a view nobody
// watches, and with a view watched like the page does (status.json every 500 ms, map.png every second,
// from a thread of this process). Prints wall times, their ratios, and the time spent in
// LiveView::publish (the only view code on the loop's thread).
//   usage: mapcomm-bench-view SCENARIO [ROUNDS]
#include "mapcomm/view/LiveView.hpp"  // first: httplib.h brings <resolv.h>, whose _res macro breaks Eigen

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "mapcomm/app/DecoderChoice.hpp"
#include "mapcomm/core/InProcessRun.hpp"

using namespace mapcomm;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kPort = 18765;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

struct Timing {
  double wall = 0.0;
  double publish = 0.0;
};

Timing runOnce(const io::LoadedScenario& loaded, int mode) {  // 0: no view, 1: idle view, 2: watched view
  std::unique_ptr<view::LiveView> view;
  if (mode > 0) view = std::make_unique<view::LiveView>(kPort, loaded, Framework::AbstractionSelection, 1);
  std::atomic<bool> running{true};
  std::thread watcher;
  if (mode == 2)
    watcher = std::thread([&] {
      httplib::Client client("127.0.0.1", kPort);
      for (int tick = 0; running; ++tick) {
        client.Get("/status.json");
        if (tick % 2 == 0) client.Get("/map.png");
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
      }
    });
  Timing timing;
  const auto start = Clock::now();
  StepObserver observer;
  if (view)
    observer = [&](ActorAgent& actor, const PlanPacket& plan, const StepRecord& record) {
      const auto before = Clock::now();
      view->publish(actor, plan, record);
      timing.publish += seconds(before);
    };
  runInProcess(loaded.scenario, loaded.map, loaded.codebook(), Framework::AbstractionSelection, 1,
               app::decoderFactoryFor(loaded.scenario), observer);
  timing.wall = seconds(start);
  running = false;
  if (watcher.joinable()) watcher.join();
  return timing;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: mapcomm-bench-view SCENARIO [ROUNDS]\n";
    return 2;
  }
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const io::LoadedScenario loaded = io::loadScenario(argv[1]);
  double wall[3] = {0, 0, 0}, publish[3] = {0, 0, 0};
  std::cout << "round  no-view  view-idle  view-watched   (s, in-process AS seed 1)\n";
  for (int round = 1; round <= rounds; ++round) {
    Timing t[3];
    for (int mode = 0; mode < 3; ++mode) {
      t[mode] = runOnce(loaded, mode);
      wall[mode] += t[mode].wall;
      publish[mode] += t[mode].publish;
    }
    std::printf("%5d  %7.3f  %9.3f  %12.3f\n", round, t[0].wall, t[1].wall, t[2].wall);
  }
  std::printf("mean   %7.3f  %9.3f  %12.3f\n", wall[0] / rounds, wall[1] / rounds, wall[2] / rounds);
  std::printf("ratio to no-view: idle %.3f, watched %.3f; publish() per run: idle %.1f ms (%.2f%% of the run), watched %.1f ms (%.2f%%)\n",
              wall[1] / wall[0], wall[2] / wall[0], 1000 * publish[1] / rounds, 100 * publish[1] / wall[1],
              1000 * publish[2] / rounds, 100 * publish[2] / wall[2]);
  return 0;
}
