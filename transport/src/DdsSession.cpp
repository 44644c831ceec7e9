#include "mapcomm/transport/DdsSession.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>

#include "mapcomm/transport/StatisticsStrippingTransport.hpp"
#include "mapcomm/transport/WireCodec.hpp"
#include "mapcommPubSubTypes.h"

namespace mapcomm::transport {

// Not "dds": that name clashes with a global ::dds namespace in the Fast DDS headers.
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr const char* kParticipantProfile = "mapcomm_participant";
constexpr std::int32_t kDataDepth = 64;                // see DdsSession.hpp for why
constexpr std::uint32_t kHeartbeatPeriodNs = 100'000'000;  // 100 ms
// Pause if the reader keeps signalling unread data that take() cannot find (defensive).
constexpr std::chrono::milliseconds kNoSpinPause{5};

constexpr std::size_t kTopicCount = 3;
constexpr std::array<Topic, kTopicCount> kTopics{Topic::Abstraction, Topic::Plan, Topic::Hello};
std::size_t index(Topic topic) { return static_cast<std::size_t>(topic); }

Duration_t toDuration(std::chrono::nanoseconds span) {
  if (span.count() <= 0) {
    return Duration_t(0, 0);
  }
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(span);
  const auto nanos = span - seconds;
  return Duration_t(static_cast<std::int32_t>(seconds.count()), static_cast<std::uint32_t>(nanos.count()));
}

bool writes(Role role, Topic topic) {
  switch (role) {
    case Role::Actor: return topic == Topic::Plan || topic == Topic::Hello;
    case Role::Sensor: return topic == Topic::Abstraction || topic == Topic::Hello;
    case Role::Test: return true;
  }
  return false;
}

bool reads(Role role, Topic topic) {
  switch (role) {
    case Role::Actor: return topic == Topic::Abstraction || topic == Topic::Hello;
    case Role::Sensor: return topic == Topic::Plan || topic == Topic::Hello;
    case Role::Test: return true;
  }
  return false;
}

// Fast DDS keeps XML profiles in one process-wide registry keyed by profile name, and silently
// keeps the first definition of a name (it only logs an error for a later file). So that a
// session never runs with a profile from another file than the one it was given, the process
// loads exactly one profile file: the first session's. Guarded by profileMutex.
std::mutex profileMutex;
std::optional<std::string> processProfile;  // canonical path of the loaded profile file

std::string canonical(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path result = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : result.string();
}

fdds::DomainParticipantQos participantQosFromProfile(const std::string& profileFile) {
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string file = canonical(profileFile);
  std::lock_guard<std::mutex> lock(profileMutex);
  if (!processProfile) {
    // The environment's default profiles (FASTRTPS_DEFAULT_PROFILES_FILE) first, so that they
    // cannot later replace the defaults; they must not define the project's profile name.
    factory->load_profiles();
    fdds::DomainParticipantQos unused;
    if (factory->get_participant_qos_from_profile(kParticipantProfile, unused) == ReturnCode::RETCODE_OK) {
      throw std::runtime_error(std::string("DDS: participant profile '") + kParticipantProfile +
                               "' is already defined by the default profiles of the environment "
                               "(FASTRTPS_DEFAULT_PROFILES_FILE?), so the one in '" + profileFile +
                               "' would be ignored; unset it or rename that profile");
    }
    if (factory->load_XML_profiles_file(file) != ReturnCode::RETCODE_OK) {
      throw std::runtime_error("DDS: cannot load the XML profile file '" + profileFile +
                               "' (not a valid Fast DDS profiles XML file)");
    }
  } else if (*processProfile != file) {
    throw std::runtime_error("DDS: this process already uses the profile file '" + *processProfile +
                             "'; it cannot also use '" + profileFile +
                             "' (Fast DDS keeps XML profiles process-wide: one profile file per process)");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode::RETCODE_OK) {
    throw std::runtime_error("DDS: the profile file '" + profileFile + "' defines no participant profile '" +
                             kParticipantProfile + "'");
  }
  // Recorded only now: a file without the profile does not lock the process to it.
  processProfile = file;
  return qos;
}

}  // namespace

std::optional<std::string> DdsSession::processProfileFile() {
  std::lock_guard<std::mutex> lock(profileMutex);
  return processProfile;
}

Role parseRole(const std::string& text) {
  if (text == "actor") return Role::Actor;
  if (text == "sensor") return Role::Sensor;
  if (text == "test") return Role::Test;
  throw std::invalid_argument("unknown DDS role '" + text + "' (expected actor, sensor or test)");
}

std::string toString(Role role) {
  switch (role) {
    case Role::Actor: return "actor";
    case Role::Sensor: return "sensor";
    case Role::Test: return "test";
  }
  return "?";
}

std::string topicName(Topic topic) {
  switch (topic) {
    case Topic::Abstraction: return "mapcomm_abstraction";
    case Topic::Plan: return "mapcomm_plan";
    case Topic::Hello: return "mapcomm_hello";
  }
  return "?";
}

struct DdsSession::Impl {
  // Counts, per writer, the matched readers of *other* participants: the writer and reader of a
  // role's Hello topic live in one participant and match each other, which must not count.
  class MatchListener : public fdds::DataWriterListener {
   public:
    MatchListener(Impl& owner, Topic topic) : owner_(owner), topic_(topic) {}
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
      const GUID_t reader = eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
      if (reader.guidPrefix == owner_.ownPrefix) {
        return;
      }
      {
        std::lock_guard<std::mutex> lock(owner_.matchMutex);
        auto& readers = owner_.remoteReaders[index(topic_)];
        if (status.current_count_change > 0) {
          readers.insert(reader);
        } else if (status.current_count_change < 0) {
          readers.erase(reader);
        }
      }
      owner_.matchChanged.notify_all();
    }

   private:
    Impl& owner_;
    Topic topic_;
  };

  Role role;
  int domain;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::array<fdds::Topic*, kTopicCount> topics{};
  std::array<fdds::DataWriter*, kTopicCount> writers{};
  std::array<fdds::DataReader*, kTopicCount> readers{};
  std::array<MatchListener, kTopicCount> listeners{MatchListener(*this, Topic::Abstraction),
                                                  MatchListener(*this, Topic::Plan),
                                                  MatchListener(*this, Topic::Hello)};
  GuidPrefix_t ownPrefix;

  std::mutex matchMutex;
  std::condition_variable matchChanged;
  std::array<std::set<GUID_t>, kTopicCount> remoteReaders;

  std::atomic<std::size_t> lastSentAbstraction{0};
  std::atomic<std::size_t> lastReceivedAbstraction{0};

  Impl(Role r, int d) : role(r), domain(d) {}
  ~Impl() { destroy(); }

  void destroy() {
    if (participant == nullptr) {
      return;
    }
    // Entities first (they reference the listeners, members of this object), then the participant.
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    participant = nullptr;
  }

  void createParticipant(const DdsConfig& config) {
    fdds::DomainParticipantQos qos = participantQosFromProfile(config.profileFile);
    qos.name("mapcomm_" + toString(role));
    for (const std::string& peer : config.initialPeers) {
      eprosima::fastrtps::rtps::Locator_t locator;
      locator.kind = LOCATOR_KIND_UDPv4;
      // Port 0: Fast DDS expands it to the domain's well-known metatraffic unicast ports of the
      // first participant ids (maxInitialPeersRange), as for a port-less XML initial peer.
      locator.port = 0;
      if (!eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, peer)) {
        throw std::invalid_argument("DDS initial peer '" + peer + "' is not an IPv4 address");
      }
      qos.wire_protocol().builtin.initialPeersList.push_back(locator);
    }
    // Every UDPv4 transport of the profile sends without Fast DDS's 60-byte statistics
    // submessage (a third of an AS abstraction datagram), and participant announcements without
    // the statistics module's physical-data properties (StatisticsStrippingTransport.hpp).
    stripStatistics(qos);
    participant = fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
    if (participant == nullptr) {
      throw std::runtime_error("DDS: cannot create the participant on domain " + std::to_string(domain) +
                               " from profile '" + kParticipantProfile + "' of '" + config.profileFile + "'");
    }
    ownPrefix = participant->guid().guidPrefix;
  }

  void createTopic(Topic topic, fdds::TypeSupport type) {
    if (type.register_type(participant) != ReturnCode::RETCODE_OK) {
      throw std::runtime_error("DDS: cannot register the type " + type.get_type_name());
    }
    topics[index(topic)] = participant->create_topic(topicName(topic), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (topics[index(topic)] == nullptr) {
      throw std::runtime_error("DDS: cannot create the topic " + topicName(topic));
    }
  }

  void createWriter(Topic topic) {
    const bool hello = topic == Topic::Hello;
    fdds::DataWriterQos qos = publisher->get_default_datawriter_qos();
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = hello ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = hello ? 1 : kDataDepth;  // Hello: only the latest matters
    qos.reliable_writer_qos().times.heartbeatPeriod = Duration_t(0, kHeartbeatPeriodNs);
    writers[index(topic)] = publisher->create_datawriter(topics[index(topic)], qos, &listeners[index(topic)],
                                                         fdds::StatusMask::publication_matched());
    if (writers[index(topic)] == nullptr) {
      throw std::runtime_error("DDS: cannot create the writer of " + topicName(topic));
    }
  }

  void createReader(Topic topic) {
    const bool hello = topic == Topic::Hello;
    fdds::DataReaderQos qos = subscriber->get_default_datareader_qos();
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = hello ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    // Hello: the peer's latest sample, plus this participant's own (skipped by take()) and
    // those of a restarted peer.
    qos.history().depth = hello ? 4 : kDataDepth;
    readers[index(topic)] = subscriber->create_datareader(topics[index(topic)], qos);
    if (readers[index(topic)] == nullptr) {
      throw std::runtime_error("DDS: cannot create the reader of " + topicName(topic));
    }
  }

  fdds::DataWriter* writer(Topic topic, const char* operation) const {
    fdds::DataWriter* w = writers[index(topic)];
    if (w == nullptr) {
      throw std::logic_error(std::string("DdsSession::") + operation + ": role " + toString(role) +
                             " does not write " + topicName(topic));
    }
    return w;
  }

  fdds::DataReader* reader(Topic topic, const char* operation) const {
    fdds::DataReader* r = readers[index(topic)];
    if (r == nullptr) {
      throw std::logic_error(std::string("DdsSession::") + operation + ": role " + toString(role) +
                             " does not read " + topicName(topic));
    }
    return r;
  }

  template <typename Sample>
  void write(Topic topic, const Sample& sample, const char* operation) {
    fdds::DataWriter* w = writer(topic, operation);
    // The DDS API takes void*; write() only reads the sample.
    if (!w->write(const_cast<Sample*>(&sample))) {
      throw std::runtime_error(std::string("DdsSession::") + operation + ": writing to " + topicName(topic) +
                               " failed");
    }
  }

  // Takes the next valid sample written by another participant, waiting until `deadline`.
  // Returns false if none arrived in time.
  template <typename Sample>
  bool take(Topic topic, Sample& sample, std::chrono::milliseconds timeout, const char* operation) {
    fdds::DataReader* r = reader(topic, operation);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool signalledButEmpty = false;
    for (;;) {
      fdds::SampleInfo info;
      bool tookAny = false;
      while (r->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
        tookAny = true;
        if (info.valid_data && info.sample_identity.writer_guid().guidPrefix != ownPrefix) {
          return true;
        }
      }
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) {
        return false;
      }
      if (signalledButEmpty && !tookAny) {
        // The reader said "unread data" but had none to take: do not spin on that signal.
        std::this_thread::sleep_for(std::min<std::chrono::nanoseconds>(deadline - now, kNoSpinPause));
      }
      // Blocks until an unread sample is in the reader or the time is up (no polling).
      signalledButEmpty = r->wait_for_unread_message(toDuration(deadline - now));
    }
  }

  bool waitForMatch(Topic topic, std::chrono::steady_clock::time_point deadline) {
    writer(topic, "waitForMatch");
    std::unique_lock<std::mutex> lock(matchMutex);
    return matchChanged.wait_until(lock, deadline, [&] { return !remoteReaders[index(topic)].empty(); });
  }
};

DdsSession::DdsSession(Role role, const DdsConfig& config) : impl_(std::make_unique<Impl>(role, config.domain)) {
  validateDdsConfig(config);
  // If anything below throws, impl_ (already constructed) is destroyed and deletes what exists.
  impl_->createParticipant(config);
  impl_->createTopic(Topic::Abstraction, fdds::TypeSupport(new msg::AbstractionPubSubType()));
  impl_->createTopic(Topic::Plan, fdds::TypeSupport(new msg::PlanPubSubType()));
  impl_->createTopic(Topic::Hello, fdds::TypeSupport(new msg::HelloPubSubType()));
  impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (impl_->publisher == nullptr || impl_->subscriber == nullptr) {
    throw std::runtime_error("DDS: cannot create the publisher / subscriber");
  }
  // Readers before writers: a writer's first match then finds a peer's reader ready.
  for (Topic topic : kTopics) {
    if (reads(role, topic)) {
      impl_->createReader(topic);
    }
  }
  for (Topic topic : kTopics) {
    if (writes(role, topic)) {
      impl_->createWriter(topic);
    }
  }
}

DdsSession::~DdsSession() = default;

Role DdsSession::role() const { return impl_->role; }
int DdsSession::domain() const { return impl_->domain; }

void DdsSession::sendAbstraction(const AbstractionPacket& packet) { writeRawAbstraction(toWire(packet)); }

void DdsSession::sendPlan(const PlanPacket& packet) { writeRawPlan(toWire(packet)); }

void DdsSession::sendHello(const HelloInfo& hello) { impl_->write(Topic::Hello, toWire(hello), "sendHello"); }

void DdsSession::writeRawAbstraction(const msg::Abstraction& sample) {
  impl_->write(Topic::Abstraction, sample, "sendAbstraction");
  impl_->lastSentAbstraction = serializedSize(sample);
}

void DdsSession::writeRawPlan(const msg::Plan& sample) { impl_->write(Topic::Plan, sample, "sendPlan"); }

ReceiveStatus DdsSession::receiveAbstraction(AbstractionPacket& out, std::chrono::milliseconds timeout,
                                             const std::optional<GridShape>& grid) {
  msg::Abstraction sample;
  if (!impl_->take(Topic::Abstraction, sample, timeout, "receiveAbstraction")) {
    return {ReceiveCode::Timeout, {}};
  }
  impl_->lastReceivedAbstraction = serializedSize(sample);
  if (auto error = fromWire(sample, out, grid)) {
    return {ReceiveCode::Malformed, *error};
  }
  return {ReceiveCode::Ok, {}};
}

ReceiveStatus DdsSession::receivePlan(PlanPacket& out, const GridShape& grid, std::chrono::milliseconds timeout) {
  msg::Plan sample;
  if (!impl_->take(Topic::Plan, sample, timeout, "receivePlan")) {
    return {ReceiveCode::Timeout, {}};
  }
  if (auto error = fromWire(sample, grid, out)) {
    return {ReceiveCode::Malformed, *error};
  }
  return {ReceiveCode::Ok, {}};
}

ReceiveStatus DdsSession::receiveHello(HelloInfo& out, std::chrono::milliseconds timeout) {
  msg::Hello sample;
  if (!impl_->take(Topic::Hello, sample, timeout, "receiveHello")) {
    return {ReceiveCode::Timeout, {}};
  }
  if (auto error = fromWire(sample, out)) {
    return {ReceiveCode::Malformed, *error};
  }
  return {ReceiveCode::Ok, {}};
}

bool DdsSession::waitForMatch(Topic topic, std::chrono::milliseconds timeout) {
  return impl_->waitForMatch(topic, std::chrono::steady_clock::now() + timeout);
}

bool DdsSession::waitForMatch(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (Topic topic : kTopics) {
    if (writes(impl_->role, topic) && !impl_->waitForMatch(topic, deadline)) {
      return false;
    }
  }
  return true;
}

bool DdsSession::flush(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (fdds::DataWriter* w : impl_->writers) {
    if (w == nullptr) {
      continue;
    }
    const auto remaining = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
    if (w->wait_for_acknowledgments(toDuration(remaining)) != ReturnCode::RETCODE_OK) {
      return false;
    }
  }
  return true;
}

std::size_t DdsSession::lastSentAbstractionBytes() const { return impl_->lastSentAbstraction; }
std::size_t DdsSession::lastReceivedAbstractionBytes() const { return impl_->lastReceivedAbstraction; }

}  // namespace mapcomm::transport
