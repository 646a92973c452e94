#include "common/transport/cyclonedds/participant.hpp"

#include <cstdio>
#include <stdexcept>

#include "common/transport/cyclonedds/config.hpp"

namespace vfleet::transport::cyclonedds {

// A Cyclone domain of this process: the configuration text it was created from, so that a second
// bus asking for another configuration on the same id is refused instead of silently sharing.
class Domain {
 public:
  Domain(dds_entity_t entity, std::string config_text, std::string description)
      : entity_(entity), config_text_(std::move(config_text)), description_(std::move(description)) {}
  ~Domain() {
    if (const dds_return_t rc = dds_delete(entity_); rc < 0) {
      std::fprintf(stderr, "vfleet transport: deleting the Cyclone domain failed: %s\n", dds_strretcode(rc));
    }
  }
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  const std::string& config_text() const { return config_text_; }
  const std::string& description() const { return description_; }

 private:
  dds_entity_t entity_;
  std::string config_text_;
  std::string description_;
};

namespace {

// RTPS ports are 7400 + 250 * domain + offsets and must stay below 65536.
constexpr int kMaxDomainId = 232;

// The domains of this process by id; an entry expires with its last participant.
std::mutex domains_mutex;
std::map<int, std::weak_ptr<Domain>> domains;

Result<std::shared_ptr<Domain>> DomainFor(int domain_id, const LoadedConfig& config, const std::string& description) {
  std::lock_guard<std::mutex> lock(domains_mutex);
  if (auto existing = domains[domain_id].lock()) {
    if (existing->config_text() != config.text) {
      return Error{config.path, "domain " + std::to_string(domain_id) +
                                    " already runs in this process with another Cyclone DDS configuration"};
    }
    return existing;
  }
  const dds_entity_t entity = dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.text.c_str());
  if (entity < 0) {
    return Error{config.path, "Cyclone DDS refused the configuration for domain " + std::to_string(domain_id) +
                                  ": " + ReturnCodeName(entity) + " (its log above says why)"};
  }
  auto domain = std::make_shared<Domain>(entity, config.text, description);
  domains[domain_id] = domain;
  return domain;
}

}  // namespace

std::string ReturnCodeName(dds_return_t code) {
  return std::string(dds_strretcode(code)) + " (" + std::to_string(code) + ")";
}

Result<std::shared_ptr<Participant>> Participant::Create(const BusOptions& options) {
  if (options.domain_id < 0 || options.domain_id > kMaxDomainId) {
    return Error{"BusOptions.domain_id",
                 std::to_string(options.domain_id) + " is outside 0.." + std::to_string(kMaxDomainId)};
  }
  auto loaded = LoadConfig(ResolveConfigPath(options), options.domain_id);
  if (!loaded) return loaded.errors();
  auto description = VerifyConfig(*loaded, options.allow_lan);
  if (!description) return description.errors();
  auto domain = DomainFor(options.domain_id, *loaded, *description);
  if (!domain) return domain.errors();

  std::shared_ptr<Participant> self(new Participant());
  self->domain_ = std::move(domain).value();
  self->transport_description_ = std::move(description).value();
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, options.participant_name.c_str());
  self->participant_ = dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (self->participant_ < 0) {
    const dds_return_t rc = self->participant_;
    self->participant_ = 0;
    return Error{loaded->path, "Cyclone DDS could not create a participant on domain " +
                                   std::to_string(options.domain_id) + ": " + ReturnCodeName(rc) +
                                   " (e.g. no free participant index: see MaxAutoParticipantIndex)"};
  }
  return self;
}

Participant::~Participant() {
  if (participant_ <= 0) return;
  // Endpoints delete themselves before releasing this object; dds_delete takes the topics along.
  if (const dds_return_t rc = dds_delete(participant_); rc < 0) {
    std::fprintf(stderr, "vfleet transport: deleting the participant failed: %s\n", dds_strretcode(rc));
  }
}

dds_entity_t Participant::TopicFor(std::string_view name, const dds_topic_descriptor_t& descriptor) {
  const std::string topic_name(name);
  const std::string type_name = descriptor.m_typename;
  std::lock_guard<std::mutex> lock(topics_mutex_);
  if (auto it = topics_.find(topic_name); it != topics_.end()) {
    if (it->second.type_name != type_name) {
      throw std::invalid_argument("vfleet transport: topic '" + topic_name + "' carries " + it->second.type_name +
                                  ", not " + type_name);
    }
    return it->second.entity;
  }
  const dds_entity_t topic = dds_create_topic(participant_, &descriptor, topic_name.c_str(), nullptr, nullptr);
  if (topic < 0) {
    throw std::runtime_error("vfleet transport: creating topic '" + topic_name + "' of type " + type_name +
                             " failed: " + ReturnCodeName(topic));
  }
  topics_.emplace(topic_name, TopicEntry{topic, type_name});
  return topic;
}

}  // namespace vfleet::transport::cyclonedds
