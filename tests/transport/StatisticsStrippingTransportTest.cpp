// The statistics-stripping transport in real DDS: two participants in this process (intraprocess
// delivery off, so every message crosses a loopback UDP socket), UDPv4 on 127.0.0.1 only, no
// multicast. The receiving participant's transport is a counting wrapper that looks at every
// datagram it receives, so the test sees the bytes the sender really put on the wire.
#include <gtest/gtest.h>

#include "TestDomain.hpp"
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/transport/TransportReceiverInterface.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "mapcomm/transport/RtpsStatisticsFilter.hpp"
#include "mapcomm/transport/StatisticsStrippingTransport.hpp"
#include "mapcommPubSubTypes.h"

using namespace mapcomm::transport;
using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::octet;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Domains 150..200: apart from the other suites' pid-derived domains on a shared host.
int testDomain() { return mapcomm::testing::claimTestDomain(); }

// What a participant received, per sending participant (GUID prefix = header bytes 8..19).
struct ReceivedCounts {
  std::mutex mutex;
  std::array<octet, 12> from{};  // the prefix to count; set before the sender starts
  std::size_t messages = 0;
  std::size_t wellFormed = 0;
  std::size_t withStatistics = 0;
  std::map<std::array<octet, 12>, std::size_t> bySender;  // every RTPS message, per sending participant
};

struct CountingDescriptor;

// A test-only chaining transport: counts received datagrams, changes nothing.
class CountingTransport : public frtps::ChainingTransport {
 public:
  explicit CountingTransport(const CountingDescriptor& descriptor);
  frtps::TransportDescriptorInterface* get_configuration() override;
  bool send(eprosima::fastrtps::rtps::SenderResource* low, const octet* buffer, uint32_t size,
            eprosima::fastrtps::rtps::LocatorsIterator* begin, eprosima::fastrtps::rtps::LocatorsIterator* end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low->send(buffer, size, begin, end, timeout);
  }
  void receive(frtps::TransportReceiverInterface* next, const octet* buffer, uint32_t size,
               const eprosima::fastrtps::rtps::Locator_t& local,
               const eprosima::fastrtps::rtps::Locator_t& remote) override;

 private:
  std::unique_ptr<CountingDescriptor> descriptor_;
};

struct CountingDescriptor : public frtps::ChainingTransportDescriptor {
  CountingDescriptor(std::shared_ptr<frtps::TransportDescriptorInterface> low, std::shared_ptr<ReceivedCounts> c)
      : frtps::ChainingTransportDescriptor(std::move(low)), counts(std::move(c)) {}
  frtps::TransportInterface* create_transport() const override { return new CountingTransport(*this); }
  std::shared_ptr<ReceivedCounts> counts;
};

CountingTransport::CountingTransport(const CountingDescriptor& descriptor)
    : frtps::ChainingTransport(descriptor), descriptor_(std::make_unique<CountingDescriptor>(descriptor)) {}
frtps::TransportDescriptorInterface* CountingTransport::get_configuration() { return descriptor_.get(); }

void CountingTransport::receive(frtps::TransportReceiverInterface* next, const octet* buffer, uint32_t size,
                                const eprosima::fastrtps::rtps::Locator_t& local,
                                const eprosima::fastrtps::rtps::Locator_t& remote) {
  {
    ReceivedCounts& c = *descriptor_->counts;
    std::lock_guard<std::mutex> lock(c.mutex);
    if (size >= kRtpsHeaderSize) {
      std::array<octet, 12> sender{};
      std::copy(buffer + 8, buffer + 20, sender.begin());
      ++c.bySender[sender];
    }
    if (size >= kRtpsHeaderSize && std::equal(c.from.begin(), c.from.end(), buffer + 8)) {
      const RtpsScan scan = scanRtpsMessage(buffer, size);
      ++c.messages;
      c.wellFormed += scan.wellFormed ? 1 : 0;
      c.withStatistics += scan.statistics > 0 ? 1 : 0;
    }
  }
  next->OnDataReceived(buffer, size, local, remote);
}

std::shared_ptr<frtps::UDPv4TransportDescriptor> loopbackUdp() {
  auto udp = std::make_shared<frtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  return udp;
}

// Loopback only, as config/dds/loopback.xml: UDPv4 on 127.0.0.1, builtin transports off, an
// explicit metatraffic unicast locator (no SPDP multicast), initial peer 127.0.0.1.
fdds::DomainParticipantQos loopbackQos(std::shared_ptr<frtps::TransportDescriptorInterface> transport) {
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(std::move(transport));
  eprosima::fastrtps::rtps::Locator_t any;
  any.kind = LOCATOR_KIND_UDPv4;
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(any);
  eprosima::fastrtps::rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, "127.0.0.1");
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  return qos;
}

class StatisticsStrippingTransportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  }
  void TearDown() override {
    for (fdds::DomainParticipant* p : participants_) {
      p->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
    }
  }

  fdds::DomainParticipant* participant(const fdds::DomainParticipantQos& qos) {
    fdds::DomainParticipant* p = fdds::DomainParticipantFactory::get_instance()->create_participant(testDomain(), qos);
    if (p != nullptr) participants_.push_back(p);
    return p;
  }

  // Runs a writer participant (QoS `senderQos`) and a counting reader participant; returns what
  // the reader's transport saw from the writer's participant and the samples it took.
  struct Outcome {
    std::size_t messages, wellFormed, withStatistics, samples;
    bool payloadsIntact;
  };
  Outcome exchange(const fdds::DomainParticipantQos& senderQos) {
    auto counts = std::make_shared<ReceivedCounts>();
    fdds::DomainParticipant* sender = participant(senderQos);
    EXPECT_NE(sender, nullptr);
    {
      std::lock_guard<std::mutex> lock(counts->mutex);
      const auto& prefix = sender->guid().guidPrefix.value;
      std::copy(std::begin(prefix), std::end(prefix), counts->from.begin());
    }
    fdds::DomainParticipant* receiver = participant(loopbackQos(std::make_shared<CountingDescriptor>(loopbackUdp(), counts)));
    EXPECT_NE(receiver, nullptr);
    if (sender == nullptr || receiver == nullptr) return {};

    fdds::TypeSupport type(new mapcomm::msg::AbstractionPubSubType());
    type.register_type(sender);
    type.register_type(receiver);
    fdds::Topic* senderTopic = sender->create_topic("mapcomm_abstraction", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::Topic* receiverTopic = receiver->create_topic("mapcomm_abstraction", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
    wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    wqos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    wqos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    fdds::DataReaderQos rqos = fdds::DATAREADER_QOS_DEFAULT;
    rqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    rqos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    rqos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    fdds::DataWriter* writer = sender->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(senderTopic, wqos);
    fdds::DataReader* reader = receiver->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(receiverTopic, rqos);
    EXPECT_NE(writer, nullptr);
    EXPECT_NE(reader, nullptr);
    if (writer == nullptr || reader == nullptr) return {};

    constexpr std::uint32_t kSamples = 20;
    for (std::uint32_t step = 1; step <= kSamples; ++step) {
      mapcomm::msg::Abstraction sample;
      sample.step(step);
      sample.payload(std::vector<std::uint8_t>(step, static_cast<std::uint8_t>(0x80 + step)));
      EXPECT_TRUE(writer->write(&sample));
    }
    // TRANSIENT_LOCAL + KEEP_ALL: the reader gets every sample whenever it matches.
    Outcome outcome{};
    outcome.payloadsIntact = true;
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (outcome.samples < kSamples && std::chrono::steady_clock::now() < deadline) {
      mapcomm::msg::Abstraction sample;
      fdds::SampleInfo info;
      if (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
        if (!info.valid_data) continue;
        ++outcome.samples;
        outcome.payloadsIntact &= sample.step() == outcome.samples &&
                                  sample.payload() == std::vector<std::uint8_t>(sample.step(), static_cast<std::uint8_t>(0x80 + sample.step()));
      } else {
        reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100'000'000));
      }
    }
    // Let the acknowledgements of the last samples and a few more messages flow.
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
    std::lock_guard<std::mutex> lock(counts->mutex);
    outcome.messages = counts->messages;
    outcome.wellFormed = counts->wellFormed;
    outcome.withStatistics = counts->withStatistics;
    return outcome;
  }

 private:
  std::vector<fdds::DomainParticipant*> participants_;
};

TEST_F(StatisticsStrippingTransportTest, WithoutTheWrapperEveryMessageCarriesStatistics) {
  // The control: shows that the counting sees the submessage when it is there.
  const Outcome outcome = exchange(loopbackQos(loopbackUdp()));
  EXPECT_EQ(outcome.samples, 20u);
  EXPECT_TRUE(outcome.payloadsIntact);
  EXPECT_GT(outcome.messages, 0u);
  EXPECT_EQ(outcome.withStatistics, outcome.messages);
}

TEST_F(StatisticsStrippingTransportTest, WithTheWrapperSamplesArriveAndNoMessageCarriesStatistics) {
  fdds::DomainParticipantQos qos = loopbackQos(loopbackUdp());
  ASSERT_EQ(stripStatisticsOnUserTransports(qos), 1u);
  const Outcome outcome = exchange(qos);
  EXPECT_EQ(outcome.samples, 20u);
  EXPECT_TRUE(outcome.payloadsIntact);
  EXPECT_GT(outcome.messages, 0u);  // discovery, DATA, HEARTBEATs
  EXPECT_EQ(outcome.wellFormed, outcome.messages);
  EXPECT_EQ(outcome.withStatistics, 0u);
}

// The initial peers (127.0.0.1, the ports of the first participant ids) hold the participant's own
// port, so its announcements also go to itself: the control receives them, the wrapper sends none.
TEST_F(StatisticsStrippingTransportTest, NoDatagramToTheParticipantsOwnPorts) {
  const auto ownMessages = [&](bool wrapped) {
    auto counts = std::make_shared<ReceivedCounts>();
    std::shared_ptr<frtps::TransportDescriptorInterface> transport = std::make_shared<CountingDescriptor>(loopbackUdp(), counts);
    if (wrapped) transport = std::make_shared<StatisticsStrippingTransportDescriptor>(transport);
    fdds::DomainParticipantQos qos = loopbackQos(transport);
    qos.wire_protocol().builtin.discovery_config.initial_announcements.count = 3;
    qos.wire_protocol().builtin.discovery_config.initial_announcements.period = eprosima::fastrtps::Duration_t(0, 100'000'000);
    fdds::DomainParticipant* p = participant(qos);
    EXPECT_NE(p, nullptr);
    if (p == nullptr) return std::size_t{0};
    std::this_thread::sleep_for(1s);  // the three initial announcements
    std::array<octet, 12> own{};
    std::copy(std::begin(p->guid().guidPrefix.value), std::end(p->guid().guidPrefix.value), own.begin());
    std::lock_guard<std::mutex> lock(counts->mutex);
    return counts->bySender.count(own) ? counts->bySender.at(own) : std::size_t{0};
  };
  EXPECT_GT(ownMessages(false), 0u);
  EXPECT_EQ(ownMessages(true), 0u);
}

TEST(StripStatisticsOnUserTransports, WrapsEachUdpv4DescriptorOnceAndNothingElse) {
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  auto udp = loopbackUdp();
  udp->maxInitialPeersRange = 8;
  auto shm = std::make_shared<frtps::SharedMemTransportDescriptor>();
  qos.transport().user_transports = {udp, shm};

  EXPECT_EQ(stripStatisticsOnUserTransports(qos), 1u);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  auto wrapped = std::dynamic_pointer_cast<StatisticsStrippingTransportDescriptor>(qos.transport().user_transports[0]);
  ASSERT_NE(wrapped, nullptr);
  EXPECT_EQ(wrapped->low_level_descriptor, udp);  // the same descriptor, not a copy: the XML's settings stay
  EXPECT_EQ(wrapped->max_initial_peers_range(), 8u);
  EXPECT_EQ(wrapped->max_message_size(), udp->max_message_size());
  EXPECT_EQ(qos.transport().user_transports[1], shm);
  EXPECT_FALSE(qos.transport().use_builtin_transports);

  // Idempotent: a wrapped descriptor is not a UDPv4 descriptor.
  EXPECT_EQ(stripStatisticsOnUserTransports(qos), 0u);
  EXPECT_EQ(qos.transport().user_transports[0], wrapped);
}

}  // namespace

namespace {

TEST(DropStatisticsPhysicalDataProperties, RemovesExactlyThePhysicalDataProperties) {
  fdds::DomainParticipantQos qos;  // Debian's build (FASTDDS_STATISTICS) adds the three, empty
  qos.properties().properties().emplace_back("fastdds.physical_data.host", "somehost");
  qos.properties().properties().emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  const std::size_t before = qos.properties().properties().size();
  const std::size_t removed = dropStatisticsPhysicalDataProperties(qos);
  EXPECT_GE(removed, 1u);
  EXPECT_EQ(qos.properties().properties().size(), before - removed);
  for (const auto& property : qos.properties().properties()) {
    EXPECT_NE(property.name().rfind("fastdds.physical_data.", 0), 0u) << property.name();
  }
  ASSERT_NE(eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), "dds.sec.auth.plugin"), nullptr);
  EXPECT_EQ(dropStatisticsPhysicalDataProperties(qos), 0u);
}

TEST(SkipFirstAnnouncement, OnlyWithInitialAnnouncementsToTakeItsPlace) {
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports = {loopbackUdp()};
  auto& initial = qos.wire_protocol().builtin.discovery_config.initial_announcements;
  initial.count = 0;
  EXPECT_FALSE(skipFirstAnnouncement(qos));  // nothing would announce until the lease announcement
  initial.count = 1;
  initial.period = eprosima::fastrtps::Duration_t(0, 100'000'000);
  EXPECT_TRUE(skipFirstAnnouncement(qos));
  auto wrapped = std::dynamic_pointer_cast<StatisticsStrippingTransportDescriptor>(qos.transport().user_transports[0]);
  ASSERT_NE(wrapped, nullptr);
  EXPECT_TRUE(wrapped->skipFirstAnnouncement);
}

}  // namespace

