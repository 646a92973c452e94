#include "common/transport/fastdds/participant.hpp"

#include <cstdio>
#include <stdexcept>

#include "common/transport/fastdds/discovery_client.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/transport_check.hpp"
#include "common/transport/security_policy.hpp"

namespace vfleet::transport::fastdds {
namespace {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// RTPS ports are 7400 + 250 * domain + offsets and must stay below 65536.
constexpr int kMaxDomainId = 232;

std::string FileUri(const std::string& path) { return "file://" + path; }

// The builtin plugins of DDS Security (PKI-DH, Access-Permissions, AES-GCM-GMAC) on `security`'s
// files, as participant properties.
std::vector<std::pair<std::string, std::string>> SecurityProperties(const security::ParticipantSecurity& security) {
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", FileUri(security.ca_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", FileUri(security.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", FileUri(security.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", FileUri(security.ca_certificate)},
      {"dds.sec.access.builtin.Access-Permissions.governance", FileUri(security.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", FileUri(security.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

const std::string* PropertyValue(const eprosima::fastrtps::rtps::PropertyPolicy& policy, const std::string& name) {
  for (const auto& p : policy.properties()) {
    if (p.name() == name) return &p.value();
  }
  return nullptr;
}

// Destructors cannot return errors: they say what failed on stderr.
void Report(const char* what, const ReturnCode& code) noexcept {
  std::fprintf(stderr, "vfleet transport: %s failed: Fast DDS return code %u\n", what, code());
}

}  // namespace

std::string ReturnCodeName(const ReturnCode& code) {
  static constexpr const char* kNames[] = {"RETCODE_OK",
                                           "RETCODE_ERROR",
                                           "RETCODE_UNSUPPORTED",
                                           "RETCODE_BAD_PARAMETER",
                                           "RETCODE_PRECONDITION_NOT_MET",
                                           "RETCODE_OUT_OF_RESOURCES",
                                           "RETCODE_NOT_ENABLED",
                                           "RETCODE_IMMUTABLE_POLICY",
                                           "RETCODE_INCONSISTENT_POLICY",
                                           "RETCODE_ALREADY_DELETED",
                                           "RETCODE_TIMEOUT",
                                           "RETCODE_NO_DATA",
                                           "RETCODE_ILLEGAL_OPERATION",
                                           "RETCODE_NOT_ALLOWED_BY_SECURITY"};
  const auto value = code();
  return value < std::size(kNames) ? kNames[value] : "return code " + std::to_string(value);
}

Result<VerifiedProfile> LoadVerifiedProfile(const BusOptions& options) {
  if (options.domain_id < 0 || options.domain_id > kMaxDomainId) {
    return Error{"BusOptions.domain_id",
                 std::to_string(options.domain_id) + " is outside 0.." + std::to_string(kMaxDomainId)};
  }
  auto loaded = LoadProfile(ResolveProfilePath(options));
  if (!loaded) return loaded.errors();
  if (!options.discovery_server.empty()) {
    auto server = ParseDiscoveryServer(options.discovery_server, "--discovery-server");
    if (!server) return server.errors();
    if (auto client = MakeDiscoveryClient(loaded.value().qos, *server, loaded->path); !client) return client.errors();
  }
  auto description = VerifyTransport(*loaded, options.allow_lan);
  if (!description) return description.errors();
  return VerifiedProfile{std::move(loaded).value(), std::move(description).value()};
}

Result<std::shared_ptr<Participant>> Participant::Create(const BusOptions& options) {
  auto verified = LoadVerifiedProfile(options);
  if (!verified) return verified.errors();
  const LoadedProfile& loaded = verified->profile;
  const std::string& description = verified->description;

  auto security = SecurityFor(options, description.find("[LAN allowed") != std::string::npos, loaded.path);
  if (!security) return security.errors();
  dds::DomainParticipantQos qos = loaded.qos;
  for (const auto& p : qos.properties().properties()) {
    if (p.name().rfind("dds.sec.", 0) == 0) {
      return Error{loaded.path, "the profile sets the DDS Security property '" + p.name() +
                                     "': security comes from --security DIR (a vfleet-keys keystore), not the profile"};
    }
  }
  if (*security) {
    for (const auto& [name, value] : SecurityProperties(**security)) qos.properties().properties().emplace_back(name, value);
  }

  std::shared_ptr<Participant> self(new Participant());
  self->transport_description_ = description + "; " + DescribeSecurity(*security);
  if (*security) self->security_role_ = (*security)->role;
  qos.name(AnnouncedName(options, security->has_value()));
  self->factory_ = dds::DomainParticipantFactory::get_shared_instance();
  self->participant_ = self->factory_->create_participant(static_cast<dds::DomainId_t>(options.domain_id),
                                                          qos, nullptr, dds::StatusMask::none());
  if (self->participant_ == nullptr) {
    return Error{loaded.path, "Fast DDS could not create a participant from profile '" +
                                   loaded.profile_name + "' on domain " + std::to_string(options.domain_id) +
                                   (*security ? " with DDS Security (the keystore's files passed vfleet's checks; "
                                                "its log above says what the middleware refused)"
                                              : " (its log above says why)")};
  }
  // What the participant runs with, not what was asked: each plugin and file, as given.
  if (*security) {
    const auto& running = self->participant_->get_qos().properties();
    for (const auto& [name, value] : SecurityProperties(**security)) {
      const std::string* got = PropertyValue(running, name);
      if (got == nullptr || *got != value) {
        return Error{loaded.path, "the participant does not run with DDS Security property '" + name + "' = '" +
                                       value + "'; refusing to go on"};
      }
    }
    self->transport_description_ += " [verified]";
  }
  // Fresh QoS objects, not PUBLISHER_QOS_DEFAULT: an XML default profile (a partition, say)
  // must not change what the bus matches.
  self->publisher_ =
      self->participant_->create_publisher(dds::PublisherQos(), nullptr, dds::StatusMask::none());
  self->subscriber_ =
      self->participant_->create_subscriber(dds::SubscriberQos(), nullptr, dds::StatusMask::none());
  if (self->publisher_ == nullptr || self->subscriber_ == nullptr) {
    return Error{loaded.path, "Fast DDS could not create the publisher or subscriber"};
  }
  return self;
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  // Endpoints delete themselves before releasing this object; what is left are the topics,
  // the publisher and the subscriber.
  if (const auto rc = participant_->delete_contained_entities(); rc != ReturnCode::RETCODE_OK) {
    Report("deleting the participant's entities", rc);
  }
  if (const auto rc = factory_->delete_participant(participant_); rc != ReturnCode::RETCODE_OK) {
    Report("deleting the participant", rc);
  }
}

dds::Topic* Participant::TopicFor(std::string_view name, const std::string& type_name,
                                  const std::function<dds::TypeSupport()>& make_type) {
  const std::string topic_name(name);
  std::lock_guard<std::mutex> lock(topics_mutex_);
  if (auto it = topics_.find(topic_name); it != topics_.end()) {
    if (it->second->get_type_name() != type_name) {
      throw std::invalid_argument("vfleet transport: topic '" + topic_name + "' carries " +
                                  it->second->get_type_name() + ", not " + type_name);
    }
    return it->second;
  }
  if (participant_->find_type(type_name).empty()) {
    dds::TypeSupport type = make_type();
    if (const auto rc = type.register_type(participant_); rc != ReturnCode::RETCODE_OK) {
      throw std::runtime_error("vfleet transport: registering type " + type_name +
                               " failed: " + ReturnCodeName(rc));
    }
  }
  dds::Topic* topic =
      participant_->create_topic(topic_name, type_name, dds::TopicQos(), nullptr, dds::StatusMask::none());
  if (topic == nullptr) {
    throw std::runtime_error("vfleet transport: creating topic '" + topic_name + "' of type " + type_name +
                             " failed (Fast DDS's log says why)");
  }
  topics_.emplace(topic_name, topic);
  return topic;
}

std::uint32_t Participant::TypeSize(const dds::Topic* topic) const {
  const dds::TypeSupport type = participant_->find_type(topic->get_type_name());
  return type.empty() ? 0 : type->m_typeSize;
}

dds::Publisher* Participant::PublisherFor(std::string_view partition) {
  if (partition.empty()) return publisher_;
  std::lock_guard<std::mutex> lock(partitions_mutex_);
  if (auto it = partition_publishers_.find(partition); it != partition_publishers_.end()) return it->second;
  dds::PublisherQos qos;
  qos.partition().push_back(std::string(partition).c_str());
  dds::Publisher* p = participant_->create_publisher(qos, nullptr, dds::StatusMask::none());
  if (p == nullptr) throw std::runtime_error("vfleet transport: a publisher in partition '" + std::string(partition) + "' failed");
  partition_publishers_.emplace(std::string(partition), p);
  return p;
}

dds::Subscriber* Participant::SubscriberFor(std::string_view partition) {
  if (partition.empty()) return subscriber_;
  std::lock_guard<std::mutex> lock(partitions_mutex_);
  if (auto it = partition_subscribers_.find(partition); it != partition_subscribers_.end()) return it->second;
  dds::SubscriberQos qos;
  qos.partition().push_back(std::string(partition).c_str());
  dds::Subscriber* s = participant_->create_subscriber(qos, nullptr, dds::StatusMask::none());
  if (s == nullptr) throw std::runtime_error("vfleet transport: a subscriber in partition '" + std::string(partition) + "' failed");
  partition_subscribers_.emplace(std::string(partition), s);
  return s;
}

dds::DataWriter* Participant::CreateWriter(dds::Topic* topic, const dds::DataWriterQos& qos, std::string_view partition) {
  dds::DataWriter* writer = PublisherFor(partition)->create_datawriter(topic, qos, nullptr, dds::StatusMask::none());
  if (writer == nullptr) {
    throw EndpointRefused("vfleet transport: creating a writer on '" + topic->get_name() +
                             "' failed (Fast DDS's log says why, e.g. inconsistent QoS" +
                             PermissionHint(security_role_, topic->get_name(), partition, true) + ")");
  }
  return writer;
}

dds::DataReader* Participant::CreateReader(dds::Topic* topic, const dds::DataReaderQos& qos,
                                           dds::DataReaderListener* listener, std::string_view partition) {
  dds::DataReader* reader =
      SubscriberFor(partition)->create_datareader(topic, qos, listener, dds::StatusMask::data_available());
  if (reader == nullptr) {
    throw EndpointRefused("vfleet transport: creating a reader on '" + topic->get_name() +
                             "' failed (Fast DDS's log says why, e.g. inconsistent QoS" +
                             PermissionHint(security_role_, topic->get_name(), partition, false) + ")");
  }
  return reader;
}

void Participant::Delete(dds::DataWriter* writer) noexcept {
  if (const auto rc = const_cast<dds::Publisher*>(writer->get_publisher())->delete_datawriter(writer);
      rc != ReturnCode::RETCODE_OK) {
    Report("deleting a writer", rc);
  }
}

void Participant::Delete(dds::DataReader* reader) noexcept {
  if (const auto rc = const_cast<dds::Subscriber*>(reader->get_subscriber())->delete_datareader(reader);
      rc != ReturnCode::RETCODE_OK) {
    Report("deleting a reader", rc);
  }
}

}  // namespace vfleet::transport::fastdds
