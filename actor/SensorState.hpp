#pragma once
// Where mapcomm-actor stands with its Sensor: the state its main loop (main.cpp) steps through,
// and that a resumed Actor rebuilds from its journal (JournalReplay.hpp).

namespace mapcomm::actor {

enum class SensorState {
  None,    // U, or no Sensor answered the first handshake: uninformed throughout, as before
  Paired,  // exchanging (stop-and-wait)
  Lost,    // went silent for --peer-timeout: uninformed, offering each step until it answers
  Done,    // told it farewell (past its horizon, or the Actor is done)
};

}  // namespace mapcomm::actor
