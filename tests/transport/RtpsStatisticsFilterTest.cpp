// The statistics-submessage filter on real messages (tests/transport/data/, captured from
// mapcomm-sensor and mapcomm-actor) and on hand-made edge cases. No DDS at run time.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "mapcomm/transport/RtpsStatisticsFilter.hpp"

using namespace mapcomm::transport;

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Captured {
  std::string what;  // tshark's summary, e.g. "INFO_DST, HEARTBEAT, Unknown[80]"
  Bytes bytes;
};

Bytes fromHex(const std::string& hex) {
  Bytes out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return out;
}

std::vector<Captured> capturedMessages() {
  const std::string path = std::string(MAPCOMM_SOURCE_DIR) + "/tests/transport/data/fastdds-2.9-loopback-messages.txt";
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read " + path);
  }
  std::vector<Captured> messages;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    const auto bar = line.find('|');
    messages.push_back({line.substr(0, bar), fromHex(line.substr(bar + 1))});
  }
  return messages;
}

Bytes strip(Bytes message) {
  message.resize(stripStatisticsSubmessages(message.data(), message.size()));
  return message;
}

// A submessage: header (id, flags, octetsToNextHeader in the flags' endianness) and body.
Bytes submessage(std::uint8_t id, bool littleEndian, const Bytes& body, std::uint16_t octets) {
  Bytes out{id, static_cast<std::uint8_t>(littleEndian ? 0x01 : 0x00)};
  if (littleEndian) {
    out.insert(out.end(), {static_cast<std::uint8_t>(octets & 0xff), static_cast<std::uint8_t>(octets >> 8)});
  } else {
    out.insert(out.end(), {static_cast<std::uint8_t>(octets >> 8), static_cast<std::uint8_t>(octets & 0xff)});
  }
  out.insert(out.end(), body.begin(), body.end());
  return out;
}
Bytes submessage(std::uint8_t id, bool littleEndian, const Bytes& body) {
  return submessage(id, littleEndian, body, static_cast<std::uint16_t>(body.size()));
}

Bytes header() {
  Bytes h{'R', 'T', 'P', 'S', 2, 3, 0x01, 0x0F};
  for (int i = 0; i < 12; ++i) h.push_back(static_cast<std::uint8_t>(0xA0 + i));
  return h;
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

const Bytes kStatisticsBody(56, 0x5A);
const Bytes kDataBody{0x00, 0x00, 0x10, 0x00, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};

TEST(RtpsStatisticsFilter, CapturedMessagesEachEndInOneStatisticsSubmessage) {
  const auto messages = capturedMessages();
  ASSERT_GE(messages.size(), 10u);
  for (const Captured& m : messages) {
    SCOPED_TRACE(m.what);
    const RtpsScan scan = scanRtpsMessage(m.bytes.data(), m.bytes.size());
    EXPECT_TRUE(scan.wellFormed);
    EXPECT_EQ(scan.statistics, 1u);
    EXPECT_EQ(scan.statisticsBytes, kStatisticsSubmessageSize);
    // What tshark saw: the last of its submessages is the unknown 0x80 one.
    EXPECT_NE(m.what.find("Unknown[80]"), std::string::npos);
  }
}

TEST(RtpsStatisticsFilter, StrippingCapturedMessagesRemovesExactlyTheTrailing60Bytes) {
  for (const Captured& m : capturedMessages()) {
    SCOPED_TRACE(m.what);
    const std::size_t n = m.bytes.size();
    ASSERT_GT(n, kRtpsHeaderSize + kStatisticsSubmessageSize);
    // Independently of the walker: the capture shows the submessage as the last 60 bytes,
    // id 0x80, little-endian flag, octetsToNextHeader 56.
    const std::size_t at = n - kStatisticsSubmessageSize;
    ASSERT_EQ(m.bytes[at], 0x80);
    ASSERT_EQ(m.bytes[at + 2] | (m.bytes[at + 3] << 8), 56);
    const Bytes expected(m.bytes.begin(), m.bytes.begin() + static_cast<std::ptrdiff_t>(at));

    const Bytes stripped = strip(m.bytes);
    EXPECT_EQ(stripped, expected);
    const RtpsScan after = scanRtpsMessage(stripped.data(), stripped.size());
    EXPECT_TRUE(after.wellFormed);
    EXPECT_EQ(after.statistics, 0u);
    EXPECT_EQ(after.submessages + 1, scanRtpsMessage(m.bytes.data(), m.bytes.size()).submessages);
  }
}

TEST(RtpsStatisticsFilter, MessagesWithoutStatisticsAreUnchangedByteForByte) {
  for (const Captured& m : capturedMessages()) {
    SCOPED_TRACE(m.what);
    const Bytes once = strip(m.bytes);
    EXPECT_EQ(strip(once), once);
  }
  const Bytes headerOnly = header();
  EXPECT_EQ(strip(headerOnly), headerOnly);
}

TEST(RtpsStatisticsFilter, TruncatedMessagesAreUnchanged) {
  // Every prefix of a captured message is either cut inside a submessage (malformed) or ends
  // before the statistics submessage: either way nothing may change.
  for (const Captured& m : capturedMessages()) {
    SCOPED_TRACE(m.what);
    for (std::size_t n = 0; n < m.bytes.size(); ++n) {
      const Bytes prefix(m.bytes.begin(), m.bytes.begin() + static_cast<std::ptrdiff_t>(n));
      ASSERT_EQ(strip(prefix), prefix) << "prefix of " << n << " bytes";
    }
  }
}

TEST(RtpsStatisticsFilter, MalformedOrForeignMessagesAreUnchanged) {
  const Bytes good = concat({header(), submessage(0x15, true, kDataBody), submessage(0x80, true, kStatisticsBody)});
  ASSERT_EQ(strip(good).size(), good.size() - 60);  // the cases below differ from this one only as said

  Bytes badMagic = good;
  badMagic[3] = 'X';
  EXPECT_EQ(strip(badMagic), badMagic);

  Bytes otherVendor = good;  // 0x80 is vendor-specific: not Fast DDS's statistics for vendor 01.10
  otherVendor[7] = 0x10;
  EXPECT_EQ(strip(otherVendor), otherVendor);

  // octetsToNextHeader of the DATA points past the end.
  Bytes overlong = concat({header(), submessage(0x15, true, kDataBody, 200), submessage(0x80, true, kStatisticsBody)});
  EXPECT_EQ(strip(overlong), overlong);

  // 1 to 3 stray bytes after the last submessage: not a submessage header.
  for (std::size_t extra = 1; extra < kSubmessageHeaderSize; ++extra) {
    Bytes trailing = good;
    trailing.insert(trailing.end(), extra, 0x80);
    EXPECT_EQ(strip(trailing), trailing) << extra << " trailing bytes";
  }

  Bytes notRtps(100, 0x80);
  EXPECT_EQ(strip(notRtps), notRtps);
  EXPECT_EQ(stripStatisticsSubmessages(nullptr, 0), 0u);
}

TEST(RtpsStatisticsFilter, StatisticsInTheMiddleAndBigEndianAreRemovedAndTheRestKeepsItsBytes) {
  const Bytes infoDst = submessage(0x0e, false, Bytes(12, 0x11));
  const Bytes data = submessage(0x15, false, kDataBody);
  const Bytes heartbeat = submessage(0x07, true, Bytes(28, 0x22));
  const Bytes statsBig = submessage(0x80, false, kStatisticsBody);
  const Bytes statsLittle = submessage(0x80, true, kStatisticsBody);

  const Bytes message = concat({header(), infoDst, statsBig, data, statsLittle, heartbeat});
  EXPECT_EQ(strip(message), concat({header(), infoDst, data, heartbeat}));
  const RtpsScan scan = scanRtpsMessage(message.data(), message.size());
  EXPECT_EQ(scan.submessages, 5u);
  EXPECT_EQ(scan.statistics, 2u);
  EXPECT_EQ(scan.statisticsBytes, 120u);
}

TEST(RtpsStatisticsFilter, ZeroOctetsToNextHeaderFollowsTheSpecification) {
  // INFO_TS with the I flag (no timestamp) and PAD may have an empty body and are not last.
  const Bytes infoTsInvalidate{0x09, 0x03, 0x00, 0x00};
  const Bytes pad{0x01, 0x01, 0x00, 0x00};
  const Bytes data = submessage(0x15, true, kDataBody);
  const Bytes stats = submessage(0x80, true, kStatisticsBody);
  EXPECT_EQ(strip(concat({header(), infoTsInvalidate, pad, stats, data})),
            concat({header(), infoTsInvalidate, pad, data}));

  // Any other submessage with 0 extends to the end of the message: a statistics submessage...
  Bytes statsToEnd = submessage(0x80, true, kStatisticsBody, 0);
  EXPECT_EQ(strip(concat({header(), data, statsToEnd})), concat({header(), data}));
  // ...or a DATA after it, which keeps its 0 (the message still ends where the DATA ends).
  Bytes dataToEnd = submessage(0x15, true, kDataBody, 0);
  EXPECT_EQ(strip(concat({header(), stats, dataToEnd})), concat({header(), dataToEnd}));
  // A 0x80 byte inside a to-the-end body is data, not a submessage.
  Bytes dataWithInnerStats = concat({submessage(0x15, true, kDataBody, 0), stats});
  const Bytes lastToEnd = concat({header(), dataWithInnerStats});
  EXPECT_EQ(strip(lastToEnd), lastToEnd);
}

TEST(RtpsStatisticsFilter, DetectsWhenTheLowLevelTransportWouldOverwriteTheMessage) {
  const auto messages = capturedMessages();
  const Bytes& original = messages.front().bytes;
  // A Fast DDS message: the transport fills its statistics submessage, as intended.
  EXPECT_TRUE(lowLevelTransportWouldOverwrite(original.data(), original.size()));
  const Bytes stripped = strip(original);
  // The stripped message normally does not look like one...
  ASSERT_NE(stripped[stripped.size() - 60], 0x80);
  EXPECT_FALSE(lowLevelTransportWouldOverwrite(stripped.data(), stripped.size()));
  // ...unless its byte at length - 60 happens to be 0x80.
  Bytes unlucky = stripped;
  unlucky.at(unlucky.size() - 60) = 0x80;
  EXPECT_TRUE(lowLevelTransportWouldOverwrite(unlucky.data(), unlucky.size()));
  // Too short to hold a header and a statistics submessage.
  const Bytes shortOne(79, 0x80);
  EXPECT_FALSE(lowLevelTransportWouldOverwrite(shortOne.data(), shortOne.size()));
}

TEST(RtpsStatisticsFilter, RecognisesParticipantAnnouncements) {
  std::size_t announcements = 0;
  for (const Captured& m : capturedMessages()) {
    const bool spdp = m.what.find("DATA(p") != std::string::npos;  // DATA(p) and DATA(p[UD])
    EXPECT_EQ(isParticipantAnnouncement(m.bytes.data(), m.bytes.size()), spdp) << m.what;
    announcements += spdp ? 1 : 0;
  }
  EXPECT_GE(announcements, 2u);
  // A truncated announcement is no announcement.
  const Bytes first = capturedMessages().front().bytes;
  ASSERT_TRUE(isParticipantAnnouncement(first.data(), first.size()));
  EXPECT_FALSE(isParticipantAnnouncement(first.data(), first.size() - 1));
}

TEST(RtpsStatisticsFilter, FindsTheSendingEndpointOfEachSubmessageKind) {
  const EntityId own{0x00, 0x00, 0x01, 0x03}, other{0x00, 0x00, 0x02, 0x03};
  const Bytes ownId(own.begin(), own.end()), otherId(other.begin(), other.end());
  const Bytes sn(8, 0x00);
  // DATA / DATA_FRAG: extraFlags, octetsToInlineQos, readerId, writerId, ...: the writer sends.
  const Bytes data = concat({header(), submessage(0x15, true, concat({{0, 0, 0x10, 0}, otherId, ownId, sn}))});
  EXPECT_TRUE(sentByEndpoint(data.data(), data.size(), {own}));
  EXPECT_FALSE(sentByEndpoint(data.data(), data.size(), {other})) << "the reader named in a DATA does not send it";
  const Bytes fragment = concat({header(), submessage(0x16, true, concat({{0, 0, 0x10, 0}, otherId, ownId, sn}))});
  EXPECT_TRUE(sentByEndpoint(fragment.data(), fragment.size(), {own}));
  // HEARTBEAT, GAP, HEARTBEAT_FRAG: readerId, writerId: the writer sends.
  for (std::uint8_t id : {0x07, 0x08, 0x13}) {
    const Bytes m = concat({header(), submessage(id, false, concat({otherId, ownId, sn}))});
    EXPECT_TRUE(sentByEndpoint(m.data(), m.size(), {own})) << int(id);
    EXPECT_FALSE(sentByEndpoint(m.data(), m.size(), {other})) << int(id);
  }
  // ACKNACK, NACK_FRAG: readerId, writerId: the reader sends.
  for (std::uint8_t id : {0x06, 0x12}) {
    const Bytes m = concat({header(), submessage(id, true, concat({ownId, otherId, sn}))});
    EXPECT_TRUE(sentByEndpoint(m.data(), m.size(), {own})) << int(id);
    EXPECT_FALSE(sentByEndpoint(m.data(), m.size(), {other})) << int(id);
  }
  // Behind an INFO_TS, with several ids to look for; none in an empty list.
  const Bytes later = concat({header(), submessage(0x09, true, Bytes(8, 0)), submessage(0x15, true, concat({{0, 0, 0x10, 0}, otherId, ownId, sn}))});
  EXPECT_TRUE(sentByEndpoint(later.data(), later.size(), {other, own}));
  EXPECT_FALSE(sentByEndpoint(later.data(), later.size(), {}));
  // Too short to hold the id, or not a well-formed message: no match.
  const Bytes cut = concat({header(), submessage(0x15, true, concat({{0, 0, 0x10, 0}, otherId, {0x00, 0x00}}))});
  EXPECT_FALSE(sentByEndpoint(cut.data(), cut.size(), {own}));
  EXPECT_FALSE(sentByEndpoint(data.data(), data.size() - 1, {own}));
  // The captured announcements name the builtin SPDP writer only.
  for (const Captured& m : capturedMessages()) {
    if (m.what.find("DATA(p") != std::string::npos) {
      EXPECT_TRUE(sentByEndpoint(m.bytes.data(), m.bytes.size(), {EntityId{0x00, 0x01, 0x00, 0xc2}})) << m.what;
      EXPECT_FALSE(sentByEndpoint(m.bytes.data(), m.bytes.size(), {own})) << m.what;
    }
  }
}

}  // namespace
