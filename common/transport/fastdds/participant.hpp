#pragma once
// One DomainParticipant with its publisher, subscriber, topics and data notifier.
//
// It is shared (std::shared_ptr) by the bus and by every writer and reader made from it, so the
// participant is deleted after the last of them, whatever order a service destroys them in, and
// always through Fast DDS's delete calls: a clean exit leaves nothing in /dev/shm.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/data_notifier.hpp"
#include "common/transport/fastdds/profile.hpp"

namespace vfleet::transport::fastdds {

namespace dds = eprosima::fastdds::dds;

// The name of a Fast DDS return code, for error messages.
std::string ReturnCodeName(const eprosima::fastrtps::types::ReturnCode_t& code);

// The profile a participant of `options` would be created from, and the description of its
// verified transport: the domain id, the profile (profile.hpp), the discovery server's client
// set-up and the transport check (transport_check.hpp), nothing created.
struct VerifiedProfile {
  LoadedProfile profile;
  std::string description;
};
Result<VerifiedProfile> LoadVerifiedProfile(const BusOptions& options);

class Participant {
 public:
  // Loads the profile (profile.hpp), verifies its transport (transport_check.hpp) and creates the
  // participant from exactly the QoS that was verified, on options.domain_id.
  static Result<std::shared_ptr<Participant>> Create(const BusOptions& options);

  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic `name` of type PubSubType, created (and the type registered) on first use. Throws
  // std::runtime_error if Fast DDS refuses, or if `name` already carries another type.
  template <typename PubSubType>
  dds::Topic* TopicFor(std::string_view name) {
    static const std::string type_name = PubSubType().getName();
    return TopicFor(name, type_name, [] { return dds::TypeSupport(new PubSubType()); });
  }

  // The bound of the topic's serialized samples (TopicDataType::m_typeSize).
  std::uint32_t TypeSize(const dds::Topic* topic) const;

  // Both throw std::runtime_error naming the topic if Fast DDS refuses. `partition` "" is the
  // default partition; another gets a publisher or subscriber of its own.
  dds::DataWriter* CreateWriter(dds::Topic* topic, const dds::DataWriterQos& qos, std::string_view partition);
  dds::DataReader* CreateReader(dds::Topic* topic, const dds::DataReaderQos& qos,
                                dds::DataReaderListener* listener, std::string_view partition);
  void Delete(dds::DataWriter* writer) noexcept;
  void Delete(dds::DataReader* reader) noexcept;

  DataNotifier& notifier() { return notifier_; }
  const std::string& transport_description() const { return transport_description_; }
  // The keystore role this participant holds ("" when it is not secure).
  const std::string& security_role() const { return security_role_; }

 private:
  Participant() = default;
  dds::Topic* TopicFor(std::string_view name, const std::string& type_name,
                       const std::function<dds::TypeSupport()>& make_type);

  // Held so that the factory outlives this participant even if a bus is destroyed during static
  // destruction.
  std::shared_ptr<dds::DomainParticipantFactory> factory_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex partitions_mutex_;
  std::map<std::string, dds::Publisher*, std::less<>> partition_publishers_;
  std::map<std::string, dds::Subscriber*, std::less<>> partition_subscribers_;
  dds::Publisher* PublisherFor(std::string_view partition);
  dds::Subscriber* SubscriberFor(std::string_view partition);
  std::mutex topics_mutex_;
  std::map<std::string, dds::Topic*, std::less<>> topics_;
  DataNotifier notifier_;
  std::string transport_description_;
  std::string security_role_;
};

}  // namespace vfleet::transport::fastdds
