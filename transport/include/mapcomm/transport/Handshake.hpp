#pragma once
// The start-up handshake both programs run (docs/protocol.md, "Pairing"): publish our hello, find
// the peer of the other role that runs the same scenario, framework, seed and session name and
// is free or has chosen us, agree on the pair, then wait until our writers match its readers.
// Any number of pairs can share a domain: hellos of other pairs are ignored, and each side keeps
// looking until its own partner appears.
#include <cstdint>
#include <string>

#include "mapcomm/transport/DdsSession.hpp"
#include "mapcomm/transport/Hello.hpp"

namespace mapcomm::transport {

enum class HandshakeOutcome {
  Accepted,  // paired, and our writers matched the partner's readers
  Refused,   // nobody acceptable answered, but some peer was refused (`refusal` says why)
  NoPeer,    // nobody answered before the deadline
  Stopped,   // the wait's stop predicate turned true
};

struct HandshakeResult {
  HandshakeOutcome outcome = HandshakeOutcome::NoPeer;
  HelloInfo mine;            // our hello as last published (partnerNonce = the partner's nonce)
  HelloInfo peer;            // the partner's hello (Accepted only)
  ParticipantKey peerKey{};  // the partner's participant (Accepted only)
  std::uint32_t session = 0; // sessionId(actor nonce, sensor nonce) (Accepted only)
  std::string refusal;       // the last refusal, if a peer was refused
  int malformedHellos = 0;   // hello samples that failed to decode (counted as rejected)
  int refusedHellos = 0;     // hellos of peers that run another scenario, framework, seed or session
};

/// Runs the handshake within `wait`. On Accepted the session is bound to the partner
/// (DdsSession::bindPartner). Precondition: mine.role is "actor" or "sensor".
HandshakeResult handshake(DdsSession& session, const HelloInfo& mine, const Wait& wait);

}  // namespace mapcomm::transport
