#pragma once
// One robot's DDS endpoint: a DomainParticipant made from an XML profile, the three topics and
// the writers / readers its role needs. Fast DDS stays behind a pimpl, so including this header
// does not pull the Fast DDS headers into the programs.
//
// Topics and QoS (both sides must use this class, or the same QoS, to match):
//   "mapcomm_abstraction" (msg::Abstraction, Sensor -> Actor)  RELIABLE, VOLATILE, KEEP_LAST 64
//   "mapcomm_plan"        (msg::Plan,        Actor -> Sensor)  RELIABLE, VOLATILE, KEEP_LAST 64
//   "mapcomm_hello"       (msg::Hello,       both ways)        RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1
// Writers send heartbeats every 100 ms (Fast DDS default: 3 s), so a lost datagram is repaired
// within about one heartbeat period instead of stalling the lock-step loop for seconds.
// Depth 64 on the data topics: the loop is lock-step (one sample per step and direction), so
// only one or two samples are normally outstanding; 64 leaves room for a reader that falls
// behind for a while (a slow planning step, a retransmission burst) before KEEP_LAST would drop
// an unacknowledged sample, while bounding memory. KEEP_ALL would instead block the writer
// forever on a dead peer.
// Data topics are VOLATILE: samples written before the peer's reader is matched are not kept
// for it. Exchange Hello first, then waitForMatch(), then data.
//
// Threading: call the member functions from one thread. Receives block (no busy waiting) up to
// their timeout. Samples written by this session itself (same participant) are skipped.
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "mapcomm.h"  // generated wire types, for the raw writes
#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/Messages.hpp"
#include "mapcomm/transport/DdsConfig.hpp"
#include "mapcomm/transport/Hello.hpp"

namespace mapcomm::transport {

/// Actor: writes Plan and Hello, reads Abstraction and Hello. Sensor: the reverse.
/// Test: every writer and reader (tests only; it also matches itself, which receives skip).
enum class Role { Actor, Sensor, Test };
Role parseRole(const std::string& text);  // "actor", "sensor", "test"; else std::invalid_argument
std::string toString(Role role);

enum class Topic { Abstraction, Plan, Hello };
std::string topicName(Topic topic);  // "mapcomm_abstraction", "mapcomm_plan", "mapcomm_hello"

enum class ReceiveCode { Ok, Timeout, Malformed };
struct ReceiveStatus {
  ReceiveCode code = ReceiveCode::Timeout;
  std::string error;  // why the sample was refused (Malformed only)
  bool ok() const { return code == ReceiveCode::Ok; }
};

class DdsSession {
 public:
  /// Validates `config` (std::invalid_argument) and creates every DDS entity; throws
  /// std::runtime_error naming what failed (profile not loadable, no participant profile
  /// "mapcomm_participant" in it, participant / topic / writer / reader creation).
  /// One profile file per process: Fast DDS keeps XML profiles in a process-wide registry by
  /// name, so every session of a process must use the profile file of the first one (else
  /// std::runtime_error). Sessions may differ in domain and initial peers.
  DdsSession(Role role, const DdsConfig& config);
  ~DdsSession();
  DdsSession(const DdsSession&) = delete;
  DdsSession& operator=(const DdsSession&) = delete;

  Role role() const;
  int domain() const;

  // ---- Sending. Throw std::logic_error if the role has no writer for the topic, and
  // std::runtime_error if the write fails. A write does not wait for delivery (see flush()).
  void sendAbstraction(const AbstractionPacket& packet);  // precondition: see toWire()
  void sendPlan(const PlanPacket& packet);                // precondition: see toWire()
  void sendHello(const HelloInfo& hello);
  /// Publishes an arbitrary sample without encoding or checks (tests: inject malformed data).
  void writeRawAbstraction(const msg::Abstraction& sample);
  void writeRawPlan(const msg::Plan& sample);

  // ---- Receiving. Waits up to `timeout` for the next sample from another participant.
  // Ok: `out` holds it. Malformed: a sample arrived but failed fromWire(); `out` is unspecified
  // and the sample is consumed. Timeout: nothing arrived. std::logic_error if the role has no
  // reader for the topic.
  ReceiveStatus receiveAbstraction(AbstractionPacket& out, std::chrono::milliseconds timeout,
                                   const std::optional<GridShape>& grid = std::nullopt);
  ReceiveStatus receivePlan(PlanPacket& out, const GridShape& grid, std::chrono::milliseconds timeout);
  ReceiveStatus receiveHello(HelloInfo& out, std::chrono::milliseconds timeout);

  /// Waits until the writer of `topic` has matched at least one reader of another participant
  /// (from then on its samples reach that reader reliably). False on timeout. std::logic_error if
  /// the role has no writer for the topic.
  bool waitForMatch(Topic topic, std::chrono::milliseconds timeout);
  /// The same for every writer of the role, within one overall timeout.
  bool waitForMatch(std::chrono::milliseconds timeout);
  /// Waits until every matched reader has acknowledged every sample written so far (call before
  /// destruction so the last samples are not lost). False on timeout.
  bool flush(std::chrono::milliseconds timeout);

  /// CDR size in bytes (serializedSize(), incl. the 4-byte encapsulation) of the last abstraction
  /// sample sent / received (including malformed ones received); 0 before the first.
  std::size_t lastSentAbstractionBytes() const;
  std::size_t lastReceivedAbstractionBytes() const;

  /// The profile file this process has loaded (canonical path), if any session was created.
  static std::optional<std::string> processProfileFile();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mapcomm::transport
