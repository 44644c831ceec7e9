#include "mapcomm/app/StopSignal.hpp"

#include <atomic>
#include <csignal>

namespace mapcomm::app {
namespace {
std::atomic<bool> gStop{false};
extern "C" void onStopSignal(int) { gStop.store(true); }
}  // namespace

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return gStop.load(); }

}  // namespace mapcomm::app
