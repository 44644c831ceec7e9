#pragma once
// SIGINT / SIGTERM set a flag that the programs' loops poll; they then write what they have.
namespace mapcomm::app {

void installStopHandlers();
bool stopRequested();

}  // namespace mapcomm::app
