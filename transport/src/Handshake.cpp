#include "mapcomm/transport/Handshake.hpp"

namespace mapcomm::transport {

HandshakeResult handshake(DdsSession& session, const HelloInfo& mine, std::chrono::milliseconds timeout,
                          const std::function<bool()>& stopRequested) {
  using namespace std::chrono;
  constexpr milliseconds kPoll{200};
  HandshakeResult result;
  session.sendHello(mine);
  const auto deadline = steady_clock::now() + timeout;
  while (steady_clock::now() < deadline) {
    if (stopRequested()) {
      result.outcome = HandshakeOutcome::Stopped;
      return result;
    }
    const ReceiveStatus status = session.receiveHello(result.peer, kPoll);
    if (status.code == ReceiveCode::Timeout) continue;
    if (!status.ok()) {
      ++result.malformedHellos;
      continue;
    }
    if (auto refusal = checkPeer(mine, result.peer)) {
      result.outcome = HandshakeOutcome::Refused;
      result.refusal = *refusal;
      session.flush(milliseconds(2000));
      return result;
    }
    const auto left = duration_cast<milliseconds>(deadline - steady_clock::now());
    result.outcome = session.waitForMatch(std::max(left, milliseconds(0))) ? HandshakeOutcome::Accepted : HandshakeOutcome::NoPeer;
    return result;
  }
  result.outcome = HandshakeOutcome::NoPeer;
  return result;
}

}  // namespace mapcomm::transport
