#include "mapcomm/transport/Handshake.hpp"

#include <map>
#include <set>

namespace mapcomm::transport {
namespace {

struct Candidate {
  HelloInfo hello;
  ParticipantKey key{};
};

}  // namespace

HandshakeResult handshake(DdsSession& session, const HelloInfo& mine, const Wait& wait) {
  HandshakeResult result;
  result.mine = mine;
  result.mine.partnerNonce = 0;
  session.sendHello(result.mine);
  const bool actor = mine.role == "actor";
  std::map<std::uint32_t, Candidate> candidates;  // acceptable peers by nonce, latest hello
  std::set<std::uint32_t> refused;
  auto choose = [&](std::uint32_t nonce) {
    if (result.mine.partnerNonce == nonce) return;
    result.mine.partnerNonce = nonce;
    session.sendHello(result.mine);
  };
  // The pair is agreed when the peer names us and we name it. The Actor proposes (it names a free
  // Sensor, or one that names it); a Sensor accepts the first Actor that names it.
  auto agreed = [&]() -> const Candidate* {
    if (actor) {
      auto it = candidates.find(result.mine.partnerNonce);
      if (it != candidates.end() && it->second.hello.partnerNonce != 0 && it->second.hello.partnerNonce != mine.nonce) {
        choose(0);  // our choice paired with another Actor meanwhile
        it = candidates.end();
      }
      if (it == candidates.end()) {
        for (const auto& [nonce, c] : candidates)
          if (c.hello.partnerNonce == 0 || c.hello.partnerNonce == mine.nonce) {
            choose(nonce);
            it = candidates.find(nonce);
            break;
          }
      }
      if (it != candidates.end() && it->second.hello.partnerNonce == mine.nonce) return &it->second;
      return nullptr;
    }
    for (const auto& [nonce, c] : candidates)
      if (c.hello.partnerNonce == mine.nonce) {
        choose(nonce);
        return &c;
      }
    return nullptr;
  };

  for (;;) {
    HelloInfo peer;
    ParticipantKey key{};
    const ReceiveStatus status = session.receiveHello(peer, key, wait);
    if (status.code == ReceiveCode::Stopped) {
      result.outcome = HandshakeOutcome::Stopped;
      return result;
    }
    if (status.code == ReceiveCode::Timeout) break;
    if (status.code == ReceiveCode::Malformed) {
      ++result.malformedHellos;
      continue;
    }
    if (peer.role == mine.role) continue;  // one of another pair
    if (auto refusal = checkPeer(mine, peer)) {
      if (refused.insert(peer.nonce).second) ++result.refusedHellos;
      result.refusal = *refusal;
      continue;
    }
    candidates[peer.nonce] = Candidate{peer, key};
    if (const Candidate* partner = agreed()) {
      result.peer = partner->hello;
      result.peerKey = partner->key;
      result.session = actor ? sessionId(mine.nonce, partner->hello.nonce) : sessionId(partner->hello.nonce, mine.nonce);
      if (!session.waitForMatch(partner->key, wait)) break;
      session.bindPartner(partner->key, result.session);
      result.outcome = HandshakeOutcome::Accepted;
      return result;
    }
  }
  if (wait.stopped()) {
    result.outcome = HandshakeOutcome::Stopped;
  } else {
    result.outcome = result.refusal.empty() ? HandshakeOutcome::NoPeer : HandshakeOutcome::Refused;
  }
  return result;
}

}  // namespace mapcomm::transport
