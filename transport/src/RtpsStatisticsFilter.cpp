#include "mapcomm/transport/RtpsStatisticsFilter.hpp"

#include <cstring>

namespace mapcomm::transport {

namespace {

constexpr std::uint8_t kPad = 0x01;
constexpr std::uint8_t kInfoTs = 0x09;
constexpr std::uint8_t kLittleEndianFlag = 0x01;

// One submessage of the chain: [begin, end) including its header.
struct Span {
  std::size_t begin;
  std::size_t end;
};

// Calls visit(id, span) for each submessage; returns false (having possibly visited a prefix)
// if the buffer is not a well-formed RTPS message from Fast DDS.
template <typename Visit>
bool walk(const std::uint8_t* buffer, std::size_t length, Visit&& visit) {
  if (buffer == nullptr || length < kRtpsHeaderSize || std::memcmp(buffer, "RTPS", 4) != 0 ||
      buffer[6] != kEprosimaVendorId[0] || buffer[7] != kEprosimaVendorId[1]) {
    return false;
  }
  std::size_t pos = kRtpsHeaderSize;
  while (pos < length) {
    if (length - pos < kSubmessageHeaderSize) {
      return false;  // a submessage header cut short
    }
    const std::uint8_t id = buffer[pos];
    const std::uint8_t flags = buffer[pos + 1];
    const std::size_t octets = (flags & kLittleEndianFlag)
                                   ? (std::size_t{buffer[pos + 2]} | (std::size_t{buffer[pos + 3]} << 8))
                                   : ((std::size_t{buffer[pos + 2]} << 8) | std::size_t{buffer[pos + 3]});
    const std::size_t bodyBegin = pos + kSubmessageHeaderSize;
    std::size_t end;
    if (octets == 0 && id != kPad && id != kInfoTs) {
      end = length;  // the last submessage, extending to the end of the message
    } else {
      if (octets > length - bodyBegin) {
        return false;  // a body cut short
      }
      end = bodyBegin + octets;
    }
    visit(id, Span{pos, end});
    pos = end;
  }
  return true;
}

}  // namespace

RtpsScan scanRtpsMessage(const std::uint8_t* buffer, std::size_t length) {
  constexpr std::uint8_t kData = 0x15;
  // DATA body: extraFlags (2), octetsToInlineQos (2), readerEntityId (4), writerEntityId (4), ...
  constexpr std::size_t kWriterIdOffset = kSubmessageHeaderSize + 8;
  constexpr std::uint8_t kSpdpWriter[4] = {0x00, 0x01, 0x00, 0xc2};
  RtpsScan scan;
  const bool ok = walk(buffer, length, [&](std::uint8_t id, Span span) {
    ++scan.submessages;
    if (id == kStatisticsSubmessageId) {
      ++scan.statistics;
      scan.statisticsBytes += span.end - span.begin;
    }
    if (id == kData && span.end - span.begin >= kWriterIdOffset + 4 &&
        std::memcmp(buffer + span.begin + kWriterIdOffset, kSpdpWriter, 4) == 0) {
      scan.participantAnnouncement = true;
    }
  });
  if (!ok) {
    return RtpsScan{};
  }
  scan.wellFormed = true;
  return scan;
}

std::size_t stripStatisticsSubmessages(std::uint8_t* buffer, std::size_t length) {
  // Validate the whole chain before touching a byte: malformed input stays as it is.
  const RtpsScan scan = scanRtpsMessage(buffer, length);
  if (!scan.wellFormed || scan.statistics == 0) {
    return length;
  }
  // Compact: submessages are visited in order and `out` never passes the current one, so the
  // walk (which reads each header before its bytes can be overwritten) sees the original chain.
  std::size_t out = kRtpsHeaderSize;
  walk(buffer, length, [&](std::uint8_t id, Span span) {
    if (id == kStatisticsSubmessageId) {
      return;
    }
    if (out != span.begin) {
      std::memmove(buffer + out, buffer + span.begin, span.end - span.begin);
    }
    out += span.end - span.begin;
  });
  return out;
}

bool lowLevelTransportWouldOverwrite(const std::uint8_t* buffer, std::size_t length) {
  return length >= kRtpsHeaderSize + kStatisticsSubmessageSize &&
         buffer[length - kStatisticsSubmessageSize] == kStatisticsSubmessageId;
}

bool isParticipantAnnouncement(const std::uint8_t* buffer, std::size_t length) {
  return scanRtpsMessage(buffer, length).participantAnnouncement;
}

bool sentByEndpoint(const std::uint8_t* buffer, std::size_t length, const std::vector<EntityId>& own) {
  // Offset of the sending endpoint's id from the submessage's first byte (its header included).
  const auto senderIdOffset = [](std::uint8_t id) -> std::size_t {
    switch (id) {
      case 0x15:  // DATA: extraFlags (2), octetsToInlineQos (2), readerId, writerId
      case 0x16:  // DATA_FRAG: the same
        return kSubmessageHeaderSize + 8;
      case 0x07:  // HEARTBEAT: readerId, writerId
      case 0x08:  // GAP: readerId, writerId
      case 0x13:  // HEARTBEAT_FRAG: readerId, writerId
        return kSubmessageHeaderSize + 4;
      case 0x06:  // ACKNACK: readerId, writerId
      case 0x12:  // NACK_FRAG: readerId, writerId
        return kSubmessageHeaderSize;
      default:
        return 0;  // no endpoint id
    }
  };
  bool found = false;
  const bool ok = walk(buffer, length, [&](std::uint8_t id, Span span) {
    const std::size_t offset = senderIdOffset(id);
    if (found || offset == 0 || span.end - span.begin < offset + 4) return;
    for (const EntityId& e : own) {
      if (std::memcmp(buffer + span.begin + offset, e.data(), e.size()) == 0) found = true;
    }
  });
  return ok && found;
}

}  // namespace mapcomm::transport
