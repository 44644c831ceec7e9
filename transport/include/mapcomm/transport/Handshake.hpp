#pragma once
// The start-up handshake both programs run: publish our hello, wait for the peer's, refuse a
// peer that runs another scenario or framework (checkPeer), then wait until our writers match.
#include <chrono>
#include <functional>
#include <string>

#include "mapcomm/transport/DdsSession.hpp"
#include "mapcomm/transport/Hello.hpp"

namespace mapcomm::transport {

enum class HandshakeOutcome {
  Accepted,  // the peer agrees and our writers matched its readers
  Refused,   // the peer runs another scenario or framework (`refusal` says which)
  NoPeer,    // nobody answered within the timeout
  Stopped,   // `stopRequested` returned true
};

struct HandshakeResult {
  HandshakeOutcome outcome = HandshakeOutcome::NoPeer;
  HelloInfo peer;
  std::string refusal;
  int malformedHellos = 0;  // hello samples that failed to decode (counted as rejected)
};

/// Runs the handshake within `timeout`, polling `stopRequested` every 200 ms. On refusal it
/// lingers up to 2 s so that the peer also receives our hello and refuses in turn.
HandshakeResult handshake(DdsSession& session, const HelloInfo& mine, std::chrono::milliseconds timeout,
                          const std::function<bool()>& stopRequested);

}  // namespace mapcomm::transport
