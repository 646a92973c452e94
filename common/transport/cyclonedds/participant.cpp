#include "common/transport/cyclonedds/participant.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "common/transport/cyclonedds/config.hpp"
#include "common/transport/security_policy.hpp"

namespace vfleet::transport::cyclonedds {

namespace {

// RTPS ports are 7400 + 250 * domain + 10 + 2 * participant index (+ 1 for data): all of a
// domain's must stay below 65536.
constexpr int kMaxDomainId = 232;
constexpr int kPortsBase = 7410;
constexpr int kPortsPerDomain = 250;

// The Cyclone domains of this process by id: the configuration text each was created from (so
// that a second bus asking for another one on the same id is refused instead of silently
// sharing) and how many participants use it. Creating, counting and deleting happen under one
// lock, so a domain being deleted can never be found by a new bus.
struct DomainEntry {
  dds_entity_t entity;
  std::string config_text;
  int users;
};
std::mutex domains_mutex;
std::map<int, DomainEntry> domains;

// Cyclone is given the verified text as a file of its own: a file is parsed strictly (no
// fragments after the root, no abbreviated element names), unlike a configuration string, and a
// private copy cannot change between the check and its use.
Result<dds_entity_t> CreateDomain(int domain_id, const LoadedConfig& config) {
  char path[] = "/tmp/vfleet-cyclonedds-XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0) return Error{config.path, std::string("cannot write a private copy: ") + std::strerror(errno)};
  const bool written = ::write(fd, config.text.data(), config.text.size()) ==
                       static_cast<ssize_t>(config.text.size());
  ::close(fd);
  dds_entity_t entity = DDS_RETCODE_ERROR;
  if (written) entity = dds_create_domain(static_cast<dds_domainid_t>(domain_id), (std::string("file://") + path).c_str());
  ::unlink(path);
  if (!written) return Error{config.path, "cannot write a private copy of the configuration"};
  if (entity < 0) {
    return Error{config.path, "Cyclone DDS refused the configuration for domain " + std::to_string(domain_id) +
                                  ": " + ReturnCodeName(entity) + " (its log above says why)"};
  }
  return entity;
}

std::string FileUri(const std::string& path) { return "file:" + path; }

// The <Security> element for `security`'s files (the builtin plugins, which Debian's libddsc
// loads from its own plugin folder).
std::string SecurityElement(const security::ParticipantSecurity& security) {
  return "<Security><Authentication><IdentityCA>" + FileUri(security.ca_certificate) +
         "</IdentityCA><IdentityCertificate>" + FileUri(security.certificate) +
         "</IdentityCertificate><PrivateKey>" + FileUri(security.private_key) +
         "</PrivateKey></Authentication><AccessControl><PermissionsCA>" + FileUri(security.ca_certificate) +
         "</PermissionsCA><Governance>" + FileUri(security.governance) + "</Governance><Permissions>" +
         FileUri(security.permissions) + "</Permissions></AccessControl><Cryptographic/></Security>";
}

// The verified configuration with the keystore's <Security> as the first child of its <Domain>.
Result<bool> AddSecurity(LoadedConfig& config, const security::ParticipantSecurity& security) {
  if (config.text.find("<Security") != std::string::npos) {
    return Error{config.path, "the configuration has a <Security> element: security comes from --security DIR (a "
                              "vfleet-keys keystore), not the profile"};
  }
  const auto domain = config.text.find("<Domain");
  const auto open_end = domain == std::string::npos ? domain : config.text.find('>', domain);
  if (open_end == std::string::npos || config.text[open_end - 1] == '/') {
    return Error{config.path, "no <Domain> element to add DDS Security to"};
  }
  config.text.insert(open_end + 1, SecurityElement(security));
  // What the domain is made from: exactly one <Security>, ours.
  if (config.text.find(SecurityElement(security)) == std::string::npos ||
      config.text.find("<Security", config.text.find("<Security") + 1) != std::string::npos) {
    return Error{config.path, "DDS Security could not be added to the configuration; refusing to go on"};
  }
  return true;
}

Result<bool> AcquireDomain(int domain_id, const LoadedConfig& config) {
  std::lock_guard<std::mutex> lock(domains_mutex);
  if (auto it = domains.find(domain_id); it != domains.end()) {
    if (it->second.config_text != config.text) {
      return Error{config.path, "domain " + std::to_string(domain_id) +
                                    " already runs in this process with another Cyclone DDS configuration"};
    }
    ++it->second.users;
    return true;
  }
  auto entity = CreateDomain(domain_id, config);
  if (!entity) return entity.errors();
  domains.emplace(domain_id, DomainEntry{*entity, config.text, 1});
  return true;
}

void ReleaseDomain(int domain_id) noexcept {
  std::lock_guard<std::mutex> lock(domains_mutex);
  const auto it = domains.find(domain_id);
  if (it == domains.end() || --it->second.users > 0) return;
  if (const dds_return_t rc = dds_delete(it->second.entity); rc < 0) {
    std::fprintf(stderr, "vfleet transport: deleting the Cyclone domain failed: %s\n", dds_strretcode(rc));
  }
  domains.erase(it);
}

}  // namespace

std::string ReturnCodeName(dds_return_t code) {
  return std::string(dds_strretcode(code)) + " (" + std::to_string(code) + ")";
}

Result<VerifiedConfig> LoadVerifiedConfig(const BusOptions& options) {
  if (options.domain_id < 0 || options.domain_id > kMaxDomainId) {
    return Error{"BusOptions.domain_id",
                 std::to_string(options.domain_id) + " is outside 0.." + std::to_string(kMaxDomainId)};
  }
  if (!options.discovery_server.empty()) {
    return Error{"--discovery-server", "Cyclone DDS 0.10 has no discovery server (that is Fast DDS's); a Cyclone "
                                       "process discovers through its configuration's unicast peers (docs/dds.md §8)"};
  }
  auto loaded = LoadConfig(ResolveConfigPath(options), options.domain_id);
  if (!loaded) return loaded.errors();
  auto description = VerifyConfig(*loaded, options.allow_lan);
  if (!description) return description.errors();
  const int highest_index = HighestParticipantIndex(loaded->text);
  if (const int port = kPortsBase + kPortsPerDomain * options.domain_id + 2 * highest_index + 1; port > 65535) {
    return Error{loaded->path, "domain " + std::to_string(options.domain_id) + " with participant indices up to " +
                                   std::to_string(highest_index) + " would need UDP port " + std::to_string(port) +
                                   ": choose a lower domain id"};
  }
  return VerifiedConfig{std::move(loaded).value(), std::move(description).value()};
}

Result<std::shared_ptr<Participant>> Participant::Create(const BusOptions& options) {
  auto verified = LoadVerifiedConfig(options);
  if (!verified) return verified.errors();
  const LoadedConfig& loaded = verified->config;
  const std::string& description = verified->description;
  auto security = SecurityFor(options, description.find("[LAN allowed") != std::string::npos, loaded.path);
  if (!security) return security.errors();
  LoadedConfig config = loaded;
  if (*security) {
    if (auto added = AddSecurity(config, **security); !added) return added.errors();
  }
  if (auto acquired = AcquireDomain(options.domain_id, config); !acquired) return acquired.errors();

  std::shared_ptr<Participant> self(new Participant());
  self->domain_id_ = options.domain_id;
  self->transport_description_ = description + "; " + DescribeSecurity(*security) +
                                 (*security ? " [verified]" : "");
  if (*security) self->security_role_ = (*security)->role;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, AnnouncedName(options, security->has_value()).c_str());
  self->participant_ = dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (self->participant_ < 0) {
    const dds_return_t rc = self->participant_;
    self->participant_ = 0;
    return Error{loaded.path, "Cyclone DDS could not create a participant on domain " +
                                   std::to_string(options.domain_id) + ": " + ReturnCodeName(rc) +
                                   (*security ? " with DDS Security (the keystore's files passed vfleet's checks; "
                                                "its log above says what the middleware refused)"
                                              : " (e.g. no free participant index: see MaxAutoParticipantIndex)")};
  }
  return self;
}

Participant::~Participant() {
  // Endpoints delete themselves before releasing this object; dds_delete takes the topics along.
  if (participant_ > 0) {
    if (const dds_return_t rc = dds_delete(participant_); rc < 0) {
      std::fprintf(stderr, "vfleet transport: deleting the participant failed: %s\n", dds_strretcode(rc));
    }
  }
  if (domain_id_ >= 0) ReleaseDomain(domain_id_);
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
