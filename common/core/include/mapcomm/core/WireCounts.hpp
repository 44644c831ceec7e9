#pragma once
// What one program put on the wire, as counted by its DDS transport (transport/
// StatisticsStrippingTransport.hpp). Plain numbers, no DDS header: the result files and the
// report take them from here.
#include <cstdint>

namespace mapcomm {

/// Bytes of one datagram's IPv4 and UDP headers (no IP options): a datagram of an RTPS message
/// of n bytes costs n + kIpv4UdpHeaderBytes IPv4 bytes on the wire.
inline constexpr std::uint64_t kIpv4UdpHeaderBytes = 20 + 8;

/// Datagrams and their IPv4 bytes (RTPS message + 8 bytes UDP + 20 bytes IP each).
struct WireTally {
  std::uint64_t datagrams = 0;
  std::uint64_t bytes = 0;
};

/// A program's sent datagrams, split by what they carry:
/// - data: a submessage of one of the program's own Plan or Abstraction endpoints (its DATA,
///   HEARTBEAT, GAP as a writer; its ACKNACK, NACK_FRAG as a reader);
/// - discovery: everything else (participant announcements, builtin endpoints, the Hello topic).
/// A datagram sent to several destinations counts once per destination, as on the wire.
struct WireCounts {
  WireTally discovery;
  WireTally data;
  WireTally total() const { return {discovery.datagrams + data.datagrams, discovery.bytes + data.bytes}; }
};

}  // namespace mapcomm
