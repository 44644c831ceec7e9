// config/dds/loopback.xml (the default) with stripStatistics(): loopback only, and participants
// with ids above the initial-peer range (ids 0 and 1) are still found, without waiting for a
// periodic announcement. Participants of this process talk over loopback UDP (intraprocess
// delivery off). Every wait is bounded (8 s, against the 300 s announcement period the test sets,
// and the 60 s ctest timeout).
#include <gtest/gtest.h>

#include "TestDomain.hpp"
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "mapcomm/transport/StatisticsStrippingTransport.hpp"

using namespace mapcomm::transport;
using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
using eprosima::fastrtps::rtps::GuidPrefix_t;

namespace {

const std::string kProfile = std::string(MAPCOMM_SOURCE_DIR) + "/config/dds/loopback.xml";

int testDomain() { return mapcomm::testing::claimTestDomain(); }

// Remembers which remote participants this one has discovered.
class Discoveries : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      known_.insert(info.info.m_guid.guidPrefix);
    }
    changed_.notify_all();
  }
  bool waitFor(const GuidPrefix_t& prefix, std::chrono::seconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return known_.count(prefix) > 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::set<GuidPrefix_t> known_;
};

class LeanDiscoveryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
    ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(kProfile), ReturnCode::RETCODE_OK);
    ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile("mapcomm_participant", qos_),
              ReturnCode::RETCODE_OK);
    // Participant discovery only: these bare participants have no endpoints, so the profile's
    // static endpoint discovery (which needs the description DdsSession writes) is replaced by
    // the simple one; SPDP, what this test is about, is the profile's.
    qos_.wire_protocol().builtin.discovery_config.use_STATIC_EndpointDiscoveryProtocol = false;
    qos_.wire_protocol().builtin.discovery_config.use_SIMPLE_EndpointDiscoveryProtocol = true;
  }
  void TearDown() override {
    for (fdds::DomainParticipant* p : participants_) {
      fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
    }
  }

  // A participant of the profile with the given participant id (so its metatraffic port is that
  // of the id), periodic announcements pushed far beyond the test's waits, so that only the
  // start-up announcements and the answers to them can make it found.
  fdds::DomainParticipant* participant(int id, Discoveries& listener) {
    fdds::DomainParticipantQos qos = qos_;
    qos.wire_protocol().participant_id = id;
    qos.wire_protocol().builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(600, 0);
    qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(300, 0);
    stripStatistics(qos);
    fdds::DomainParticipant* p =
        fdds::DomainParticipantFactory::get_instance()->create_participant(testDomain(), qos, &listener);
    if (p != nullptr) participants_.push_back(p);
    return p;
  }

  fdds::DomainParticipantQos qos_;
  // Outlive the participants (deleted in TearDown), which call them until they are deleted.
  Discoveries sensorSeen_, actorSeen_, monitorSeen_;
  std::vector<fdds::DomainParticipant*> participants_;
};

TEST_F(LeanDiscoveryTest, IsLoopbackOnlyWithTheStartUpAnnouncementThatReplacesTheSkippedOne) {
  const auto& transport = qos_.transport();
  EXPECT_FALSE(transport.use_builtin_transports);
  ASSERT_EQ(transport.user_transports.size(), 1u);
  auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport.user_transports[0]);
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(udp->maxInitialPeersRange, 2u);
  const auto& builtin = qos_.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_EQ(builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_FALSE(builtin.use_WriterLivelinessProtocol);
  EXPECT_GE(builtin.discovery_config.initial_announcements.count, 1u);  // else no first announcement is skipped

  fdds::DomainParticipantQos stripped = qos_;
  EXPECT_TRUE(skipFirstAnnouncement(stripped));
}

TEST_F(LeanDiscoveryTest, ParticipantWithIdSevenFindsAndIsFoundByThePair) {
  Discoveries& sensorSeen = sensorSeen_;
  Discoveries& actorSeen = actorSeen_;
  Discoveries& monitorSeen = monitorSeen_;
  fdds::DomainParticipant* sensor = participant(0, sensorSeen);
  fdds::DomainParticipant* actor = participant(1, actorSeen);
  ASSERT_NE(sensor, nullptr);
  ASSERT_NE(actor, nullptr);
  const GuidPrefix_t sensorId = sensor->guid().guidPrefix;
  const GuidPrefix_t actorId = actor->guid().guidPrefix;
  ASSERT_TRUE(sensorSeen.waitFor(actorId, 8s));
  ASSERT_TRUE(actorSeen.waitFor(sensorId, 8s));

  // Joins later, on a port outside the initial-peer range of everyone (ids 0 and 1).
  fdds::DomainParticipant* monitor = participant(7, monitorSeen);
  ASSERT_NE(monitor, nullptr);
  const GuidPrefix_t monitorId = monitor->guid().guidPrefix;
  EXPECT_TRUE(sensorSeen.waitFor(monitorId, 8s));
  EXPECT_TRUE(actorSeen.waitFor(monitorId, 8s));
  EXPECT_TRUE(monitorSeen.waitFor(sensorId, 8s));  // the answers reached it: no wait for the 300 s period
  EXPECT_TRUE(monitorSeen.waitFor(actorId, 8s));
}

}  // namespace
