#pragma once
// Removal of Fast DDS's statistics submessage from an RTPS message: pure byte walking, no DDS
// header, so that it is unit-testable on captured datagrams.
//
// Debian's Fast DDS 2.9 is built with FASTDDS_STATISTICS: RTPSMessageGroup::flush appends a
// 60-byte vendor submessage (id 0x80, 4-byte header + 56-byte body) to every RTPS message
// (src/cpp/statistics/rtps/messages/RTPSStatisticsMessages.hpp, add_statistics_submessage).
// Receivers skip unknown vendor submessages (RTPS 2.x, 8.3.4.1), so a message without it is
// still a standard message that every DDS implementation, Fast DDS included, accepts.
//
// RTPS message layout (RTPS 2.x, 8.3.3 and 8.3.4): a 20-byte header ("RTPS", version 2 bytes,
// vendorId 2 bytes, guidPrefix 12 bytes), then submessages, each a 4-byte header
//   submessageId (1 byte), flags (1 byte, bit 0 = E: 1 little endian, 0 big endian),
//   octetsToNextHeader (uint16 in the E endianness)
// and octetsToNextHeader bytes of body. octetsToNextHeader == 0 means "the submessage extends
// to the end of the message", except for PAD (0x01) and INFO_TS (0x09), where it means an
// empty body (an INFO_TS with the I flag has none and need not be last).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mapcomm::transport {

/// Submessage id of Fast DDS's statistics submessage (FASTDDS_STATISTICS_NETWORK_SUBMESSAGE).
/// Ids 0x80..0xFF are vendor-specific: 0x80 means "statistics" only in messages whose header
/// carries eProsima's vendor id, kEprosimaVendorId.
constexpr std::uint8_t kStatisticsSubmessageId = 0x80;
constexpr std::uint8_t kEprosimaVendorId[2] = {0x01, 0x0F};
constexpr std::size_t kRtpsHeaderSize = 20;
constexpr std::size_t kSubmessageHeaderSize = 4;
/// Size of the statistics submessage as Fast DDS 2.9 writes it (header + StatisticsSubmessageData).
constexpr std::size_t kStatisticsSubmessageSize = 60;

/// What walking a buffer found.
struct RtpsScan {
  bool wellFormed = false;            ///< "RTPS" header, eProsima vendor id, submessage chain ends exactly at the end
  std::size_t submessages = 0;        ///< number of submessages (if wellFormed)
  std::size_t statistics = 0;         ///< of which 0x80 statistics submessages (if wellFormed)
  std::size_t statisticsBytes = 0;    ///< their total size, headers included (if wellFormed)
  bool participantAnnouncement = false;  ///< carries an SPDP DATA(p) (isParticipantAnnouncement)
};

/// Walks the submessage chain of `buffer[0, length)` without changing it. A buffer that does not
/// start with an RTPS header carrying eProsima's vendor id, or whose chain does not end exactly at
/// `length` (a submessage header or body cut short), is not wellFormed.
RtpsScan scanRtpsMessage(const std::uint8_t* buffer, std::size_t length);

/// Removes every statistics submessage (id 0x80) from a well-formed RTPS message in place and
/// returns the new length; every other byte keeps its value and order (the bytes after a removed
/// submessage move up). Returns `length` and leaves the buffer untouched if the buffer is not a
/// well-formed RTPS message from Fast DDS (scanRtpsMessage) or has no statistics submessage.
/// Precondition: buffer points to `length` writable bytes (nullptr only with length 0).
std::size_t stripStatisticsSubmessages(std::uint8_t* buffer, std::size_t length);

/// True if Fast DDS's UDP/TCP transport, when given `buffer[0, length)` to send, would take its
/// last 60 bytes for a statistics submessage and overwrite the last 56 with statistics data:
/// it only checks that byte length - 60 is 0x80 (get_statistics_message_pos in
/// RTPSStatisticsMessages.hpp, called from UDPTransportInterface::send). A stripped message for
/// which this is true must not be handed to that transport (send the original instead).
bool lowLevelTransportWouldOverwrite(const std::uint8_t* buffer, std::size_t length);

/// True if `buffer` is a well-formed RTPS message from Fast DDS (scanRtpsMessage) that carries a
/// DATA submessage (id 0x15) of the SPDP participant writer (writerEntityId 0x000100c2, RTPS
/// 2.x 9.3.1.3): a participant announcement, DATA(p) or its dispose DATA(p[UD]).
bool isParticipantAnnouncement(const std::uint8_t* buffer, std::size_t length);

/// An RTPS entity id (RTPS 2.x 9.3.1.2: entityKey 3 bytes, entityKind 1 byte), as on the wire.
using EntityId = std::array<std::uint8_t, 4>;

/// True if `buffer` is a well-formed RTPS message from Fast DDS (scanRtpsMessage) with a
/// submessage sent by one of the endpoints `own` of the sending participant: the writerId of a
/// DATA (0x15), DATA_FRAG (0x16), HEARTBEAT (0x07), GAP (0x08) or HEARTBEAT_FRAG (0x13), or the
/// readerId of an ACKNACK (0x06) or NACK_FRAG (0x12) (RTPS 2.x 8.3.7). A submessage too short to
/// hold the id does not match.
bool sentByEndpoint(const std::uint8_t* buffer, std::size_t length, const std::vector<EntityId>& own);

}  // namespace mapcomm::transport
